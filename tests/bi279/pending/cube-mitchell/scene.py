import common
common.frame()
