# nothing
posecell:
mcl: {}
