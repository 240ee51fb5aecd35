kicker: {policy: telepathy}
