
   
# nothing here but comments

    # and an indented one

