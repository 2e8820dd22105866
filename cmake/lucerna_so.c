/* SPDX-License-Identifier: MIT */
/* liblucerna.so is the layers linked whole (cmake/install.cmake); this file only gives the
 * target a source. */
typedef int lc_so_translation_unit_is_not_empty;
