/* SPDX-License-Identifier: MIT */
/* Lucerna — every public header at once: #include <lucerna/lucerna.h>.
 * lamp.h: the lamp model (pure functions); material.h: BI materials; status.h: errors;
 * scene.h: loading; render.h: rendering and writing images; api.h: opening any format,
 * typed getters, changes, rendering into the caller's buffer. */
#ifndef LUCERNA_LUCERNA_H
#define LUCERNA_LUCERNA_H

#include "lucerna/api.h"
#include "lucerna/lamp.h"
#include "lucerna/material.h"
#include "lucerna/render.h"
#include "lucerna/scene.h"
#include "lucerna/status.h"

#endif
