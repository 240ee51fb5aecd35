perception: {source: sonar}
