scenarios:
  no_keeper:
    goal_rate: {minimum: 0.9}
