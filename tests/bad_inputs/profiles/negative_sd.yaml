name: bad
kick:
  direction_sd_deg: -1
