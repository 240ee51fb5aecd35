robot: kicker
