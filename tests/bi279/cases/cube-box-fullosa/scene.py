# SPDX-License-Identifier: MIT
import common
common.frame(filt='BOX')
common.material().use_full_oversampling = True
