// SPDX-License-Identifier: Apache-2.0
// Binding an AXI4-Stream port of a verilated model to the harness, and the beat it carries.
#pragma once

#include <concepts>
#include <cstdint>
#include <type_traits>

#include "verilated.h"

namespace helios::tb {

// Video convention of Xilinx UG934: user marks the first pixel of a frame, last the end of a line.
struct Beat {
    uint64_t data = 0;
    bool last = false;
    bool user = false;
    bool operator==(const Beat&) const = default;
};

// T is the Verilator port type (CData/SData/IData/QData); ports wider than 64 bits (VlWide) are
// not supported. tlast/tuser may be null for streams without them.
template <class T>
struct AxisSignals {
    static_assert(std::unsigned_integral<T>, "tdata must be a CData/SData/IData/QData port");
    T* tdata;
    CData* tvalid;
    CData* tready;
    CData* tlast = nullptr;
    CData* tuser = nullptr;
    // The RTL port width when narrower than T. Verilator requires input ports to have no bits set
    // above their width (it does not mask them), so sources reject wider data.
    unsigned data_bits = 8 * sizeof(T);
};

template <class T>
AxisSignals<T> axis_signals(T* tdata, CData* tvalid, CData* tready, CData* tlast = nullptr,
                            CData* tuser = nullptr) {
    return AxisSignals<T>{tdata, tvalid, tready, tlast, tuser};
}

}  // namespace helios::tb

// HELIOS_AXIS_SLAVE(sim.dut(), s_axis) binds s_axis_tdata/_tvalid/_tready/_tlast/_tuser; the
// prefix is pasted, so any port name works (m_axis_feat -> m_axis_feat_tdata, ...). SLAVE and
// MASTER expand identically and exist so a test reads like the port list it mirrors.
#define HELIOS_AXIS_SIGNALS(dut, prefix)                                      \
    ::helios::tb::axis_signals(&(dut).prefix##_tdata, &(dut).prefix##_tvalid, \
                               &(dut).prefix##_tready, &(dut).prefix##_tlast, \
                               &(dut).prefix##_tuser)
#define HELIOS_AXIS_SIGNALS_NOSIDE(dut, prefix)                               \
    ::helios::tb::axis_signals(&(dut).prefix##_tdata, &(dut).prefix##_tvalid, \
                               &(dut).prefix##_tready)
#define HELIOS_AXIS_SLAVE(dut, prefix) HELIOS_AXIS_SIGNALS(dut, prefix)
#define HELIOS_AXIS_MASTER(dut, prefix) HELIOS_AXIS_SIGNALS(dut, prefix)
#define HELIOS_AXIS_SLAVE_NOSIDE(dut, prefix) HELIOS_AXIS_SIGNALS_NOSIDE(dut, prefix)
#define HELIOS_AXIS_MASTER_NOSIDE(dut, prefix) HELIOS_AXIS_SIGNALS_NOSIDE(dut, prefix)
