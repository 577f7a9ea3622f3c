// SPDX-License-Identifier: Apache-2.0
// Everything a core test needs to drive and observe AXI4-Stream video ports.
#pragma once

#include "helios/tb/axis_monitor.hpp"
#include "helios/tb/axis_signals.hpp"
#include "helios/tb/axis_sink.hpp"
#include "helios/tb/axis_source.hpp"
#include "helios/tb/random.hpp"
#include "helios/tb/stall.hpp"
