foot_y_m: 0.05
