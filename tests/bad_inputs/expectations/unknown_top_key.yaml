scenario:
  no_keeper: {}
