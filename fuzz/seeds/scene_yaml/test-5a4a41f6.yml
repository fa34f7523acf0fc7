# The cover

  # of the book
- add: camera
