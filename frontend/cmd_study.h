// `m44 study`: studies of the installation made by running its jobs many times; `study
// overlays`, the core-budget study of the main job at every overlay area (cmd_study.cpp).
#pragma once

#include "frontend/commands.h"

namespace front::cli {

const Command& study_command_line();

} // namespace front::cli
