# expect: exit=2 contains="physics.drag.reynolds = 'fancy': allowed values are interstitial, superficial"
physics:
  drag:
    reynolds: fancy
