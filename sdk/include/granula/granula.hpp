// SPDX-License-Identifier: MIT
#pragma once
// Umbrella header: everything a plugin includes.
#include "granula/abi.hpp"
#include "granula/export.hpp"
#include "granula/log.hpp"
#include "granula/parallel.hpp"
#include "granula/params.hpp"
#include "granula/plugin.hpp"
#include "granula/span.hpp"
#include "granula/state.hpp"
#include "granula/vec3.hpp"
#include "granula/views.hpp"
