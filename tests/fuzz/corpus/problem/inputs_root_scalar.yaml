# a problem file that is just a string
isolayout
