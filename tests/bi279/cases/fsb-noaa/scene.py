import common
common.frame(aa=False)
common.floor_sphere_box()
