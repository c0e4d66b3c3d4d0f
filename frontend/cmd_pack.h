// `m44 pack`: the operator's utilities for OS/360 volumes on 2314 pack images (Hercules CKD),
// in the way of Hercules' dasdinit, dasdload, dasdls, dasdseq and dasdcat. They work on the
// image file directly (as a DASD librarian's utility, not through the emulated channel):
// `init` writes a new volume (IPL records, VOL1, VTOC), `ls` lists the VTOC, `put` stores a
// host file as a sequential dataset or a PDS member, `get` extracts one, `check` runs the
// strict pack checker. See docs/volumes-2314.md.
#pragma once

#include "frontend/commands.h"

namespace front::cli {

// `m44 pack ARGS` through dispatch(), returning the exit code; pack_command_line() is its
// Command, the usage `m44 pack --help` prints.
int pack_command(Args args);
const Command& pack_command_line();

} // namespace front::cli
