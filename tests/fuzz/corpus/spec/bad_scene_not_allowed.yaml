# expect: exit=2 contains="scene = 'box': allowed values are periodic_settling"
scene: box
