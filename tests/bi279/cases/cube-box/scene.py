# SPDX-License-Identifier: MIT
import common
common.frame(filt='BOX')
