# Campaign-spec schema. Read by `campaign` (embedded at build time). Unknown keys are refused
# with their key path and line.
version: 1
keys:
  name:
    type: string
    required: true
    doc: "Campaign name: [A-Za-z0-9_.-]+; the default root is runs/<name>/."
  description:
    type: string
    doc: "Free text."
  root:
    type: string
    doc: "Directory for the run directories and campaign.db (relative to the working directory). Default runs/<name>."
  base:
    type: run_spec
    doc: "A run spec (nested maps or dotted keys), validated against schemas/run_spec.yaml. Keys not given take the schema default."
  sweep:
    type: map_of_lists
    doc: "Axes: run-spec key path -> list of values. The runs are the Cartesian product of all axes (zip groups count as one axis)."
  zip:
    type: list_of_maps
    doc: "Each entry is a map key path -> list; all lists of one entry have the same length and vary together as one axis."
  exclude:
    type: list_of_maps
    doc: "Each entry is a map key path -> value (or list of values); a run matching every key of an entry is dropped."
  until_error:
    type: string
    doc: "Target relative standard error of us, e.g. '2%': runs above it are extended by resuming (same as submit --until-error)."
  max_extend_factor:
    type: number
    doc: "Upper limit of the extension: run.duration grows at most by this factor over the spec's value (default 8)."
