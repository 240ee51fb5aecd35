# The keeper sways along its goal line: y = 0.5 sin(2 pi t / 5 s).
keeper: {script: sway, amplitude_m: 0.5, period_s: 5.0, phase_deg: 0}
