symbolizer:
  lost_frames: 2.5
