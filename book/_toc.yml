# Table of contents of the static book: the course home page, then every lecture notebook
# in the order of its number (a new lecture appears as soon as its notebook exists).
format: jb-book
root: index
chapters:
  - glob: "[0-9]*"
