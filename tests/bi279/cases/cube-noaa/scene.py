import common
common.frame(aa=False)
