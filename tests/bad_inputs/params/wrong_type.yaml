belief:
  keeper_lead_s: soon
