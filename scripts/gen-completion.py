#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""placeholder"""
import sys, os
os.makedirs(os.path.dirname(sys.argv[-1]), exist_ok=True)
open(sys.argv[-1], "w").write("# placeholder\n")
