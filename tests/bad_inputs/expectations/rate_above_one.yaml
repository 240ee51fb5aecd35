scenarios:
  no_keeper:
    goal_rate: {min: 1.5}
