# groups.gp - the DOF groups of modal's energy shares and one colour for each,
# shared by modes.gp and energy.gp so a group has the same colour in both.
# (enum modal_group order: wheels grey, body blues, seat green, human parts
# warm, head red.)
allgroups = "front_wheel_hop rear_wheel_hop body_bounce pitch roll seat pelvis abdomen diaphragm thorax torso back head"
colours = "#9e9e9e #555555 #1f77b4 #17becf #7fb7e6 #2ca02c #ff7f0e #f2b56b #bcbd22 #8c564b #e377c2 #9467bd #d62728"
# place of group g in list (0 if absent)
widx(list, g, i) = (i > words(list)) ? 0 : (word(list, i) eq g ? i : widx(list, g, i + 1))
gc(g) = (widx(allgroups, g, 1) > 0) ? word(colours, widx(allgroups, g, 1)) : "#000000"
