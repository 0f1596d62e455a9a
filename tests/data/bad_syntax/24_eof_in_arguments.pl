p(a, 
