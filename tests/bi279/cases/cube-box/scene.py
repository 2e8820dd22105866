import common
common.frame(filt='BOX')
