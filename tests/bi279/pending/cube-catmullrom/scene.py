import common
common.frame(filt='CATMULLROM')
