% `ilp check FOLDER`: an error naming the folder, exit code 1 (not "0 errors").
