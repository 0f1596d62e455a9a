% `ilp run FOLDER`: an error naming the folder; the goal still runs, exit code 2.
