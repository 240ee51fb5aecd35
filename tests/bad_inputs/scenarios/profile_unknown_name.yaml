name: profile_unknown_name
kicker: {profile: nao}
