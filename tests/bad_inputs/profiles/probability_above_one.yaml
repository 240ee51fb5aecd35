name: bad
falls:
  per_kick: 1.5
