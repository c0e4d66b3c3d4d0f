// What the animation system's tests share: an installation with its array area, the bytes of
// core at an address, and the message of an expected error.
#pragma once

#include "animsys/core/array_area.h"
#include "animsys/core/routines.h"
#include "tests/support/test_installation.h"

#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace anim::test {

using Bytes = std::vector<std::uint8_t>;

// An installation the animation system runs on: its overlay structure link-edited in, with the
// core it is link-edited for (as the front end's).
inline emu::InstallationConfig animation_config(emu::InstallationConfig config = {}) {
    config.overlay_structure = overlay_structure();
    config.resident_bytes = resident_region_bytes;
    config.overlay_bytes = overlay_area_bytes;
    return config;
}

// The linkage of one call on the installation's default model (high-speed registers).
inline emu::Ticks default_linkage_ns() {
    return emu::Model44CostModel(emu::default_register_option).cost_of(emu::call_linkage_profile());
}

struct Area {
    emu::test::TestInstallation installation{animation_config()};
    ArrayArea area{installation.machine->supervisor()};
    emu::CoreStorage& core() { return installation.machine->storage(); }
    Bytes bytes(std::uint32_t address, std::uint32_t length) {
        const auto view = core().view(address, length);
        return {view.begin(), view.end()};
    }
    // The whole array area, to show that a refused operation changed nothing.
    Bytes snapshot() { return bytes(area.origin(), area.length()); }
    // What a routine's call costs on this installation's model: the linkage of every call, and
    // the overlay supervisor's entry when a call goes down the tree (or starts from outside).
    emu::Ticks linkage_ns() const { return linkage_ns_of(*installation.machine); }
    emu::Ticks entry_ns() const {
        return installation.machine->cost_model().cost_of(emu::segment_entry_profile());
    }
    // Routine calls so far, every group's.
    std::uint64_t calls() const { return calls_of(*installation.machine); }
    // Makes a segment resident, so that a measured call does not include its load.
    void make_resident(std::string_view segment) {
        emu::OverlaySupervisor& o = installation.machine->overlays();
        o.enter(*o.find(segment));
    }

    static emu::Ticks linkage_ns_of(const emu::Installation& m) {
        return m.cost_model().cost_of(emu::call_linkage_profile());
    }
    static std::uint64_t calls_of(emu::Installation& m) {
        std::uint64_t n = 0;
        for (const emu::GroupId g : m.overlays().groups()) {
            n += m.overlays().group_stats(g).calls;
        }
        return n;
    }
};

// The message of the Error that f throws, or "(nothing thrown)".
template <class Error, class F> std::string error_of(F&& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "(nothing thrown)";
}

inline Bytes cat(std::initializer_list<Bytes> parts) {
    Bytes all;
    for (const Bytes& p : parts) {
        all.insert(all.end(), p.begin(), p.end());
    }
    return all;
}

} // namespace anim::test
