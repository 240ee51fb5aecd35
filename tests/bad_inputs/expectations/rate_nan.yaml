scenarios:
  no_keeper:
    goal_rate: {min: .nan}
