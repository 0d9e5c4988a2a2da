# A hand-written ball-position reading for position_levels.py (not an evoball sensor file: no
# position table, no provenance): the index of the brightest of the 32 pixels (IMAX).
name: max_index
sensor: ball_position
intensity_scale: 0.12156862745098039
language: {pixels: 32, with_minmax: true, minmax_index: true}
tree: "IMAX"
