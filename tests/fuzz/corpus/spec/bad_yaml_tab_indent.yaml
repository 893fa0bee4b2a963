# expect: exit=2 contains="yaml_tab_indent.yaml:4:"
# A tab in the indentation is not allowed by YAML.
suspension:
	re_inf: 1.0
