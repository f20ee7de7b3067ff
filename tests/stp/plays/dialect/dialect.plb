1	o_corner_dribble_fixed
# 1	o_not_written_yet
0.5	d_best_shot

# Restarts
1	k_kickoff_positions
