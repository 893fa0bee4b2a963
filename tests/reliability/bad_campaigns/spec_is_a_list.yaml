# expect: exit=2 contains="a campaign spec must be a map"
- name: rel_list
