scenarios:
  no_keeper:
    goal_ratio: {min: 0.9}
