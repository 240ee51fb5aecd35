# bad input case: a keeper threshold misspelt
symbolizer:
  lost_frames: 10
