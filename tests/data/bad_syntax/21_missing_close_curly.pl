p({a, b).
