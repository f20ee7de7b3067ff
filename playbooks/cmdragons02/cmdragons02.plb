# A playbook in the CMDragons'02 form: weight<TAB>stem of a .ply file in this folder.
# Offensive Plays
1	o2_shoot
1	o2_pass_up
1	o2_corner_dribble
1	o2_deflect

# Defensive Plays
1	d_high
1	d_middle
1	d_low
1	d_corner

# Special Plays
1	k_ours
1	k_theirs
1	f_ours
1	f_theirs
1	p_ours
1	p_theirs
