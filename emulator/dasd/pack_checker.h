// A strict checker of an OS/360 volume on a 2314 pack image: every track against its slot and
// the capacity rule, the IPL records and VOL1, the F4 device constants, every F1/F3 extent, the
// F5 free space, sequential datasets' EOF and DS1LSTAR, PDS directories and members, dates.
// Rules from Hercules' DASD sources and tools (what they miss, too) and IBM OS/360 DADSM
// (GC28-6550); the list with reasons is in docs/volumes-2314.md, "The checker".
#pragma once

#include "devices/disk_2314/ckd_image.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace emu::dasd {

struct Finding {
    enum class Severity : std::uint8_t {
        error, // the pack breaks a rule
        note,  // accepted, but worth saying (a dasdload convention, an interrupted change)
    };
    Severity severity = Severity::error;
    std::optional<std::uint16_t> cylinder;
    std::optional<std::uint16_t> head;
    std::optional<std::uint8_t> record;
    std::string dataset; // empty when the finding concerns no dataset
    std::string message;

    // "error: cyl 0 head 1 rec 4 (ANIM.BIN): ..."
    std::string text() const;
};

struct CheckReport {
    std::vector<Finding> findings;
    std::size_t errors() const;
    bool accepted() const { return errors() == 0; }
};

// Never throws for anything on the pack; every problem is a finding.
CheckReport check_pack(const dev::CkdImage& image);

} // namespace emu::dasd
