import common
common.frame(filt='GAUSSIAN')
