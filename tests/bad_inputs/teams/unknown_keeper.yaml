keeper: {script: goalie}
