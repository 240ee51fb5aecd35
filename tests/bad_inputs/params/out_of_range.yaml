kick:
  strength: 1.5
