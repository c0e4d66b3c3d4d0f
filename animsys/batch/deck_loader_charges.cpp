// The LOAD job's own checks and builds as instruction mixes; see deck_loader_charges.h.
#include "animsys/batch/deck_loader_charges.h"

#include "emulator/supervisor/supervisor.h"

#include <array>

namespace anim::batch::loader_charges {

namespace {

using emu::Op;
using emu::OpCount;

constexpr std::array<OpCount, 5> entry_profile{
    {{Op::STC, 3}, {Op::ST, 3}, {Op::STH, 7}, {Op::LH, 1}, {Op::AH, 1}}};
constexpr std::array<OpCount, 5> reference_profile{
    {{Op::STC, 1}, {Op::ST, 2}, {Op::STH, 3}, {Op::LH, 1}, {Op::AH, 1}}};
constexpr std::array<OpCount, 6> replace_profile{
    {{Op::TM, 2}, {Op::CLI, 2}, {Op::LH, 1}, {Op::LTR, 1}, {Op::BC_not_taken, 6}, {Op::MVI, 1}}};

} // namespace

void items_compared(emu::Supervisor& s, std::uint64_t entries) {
    if (entries == 0) {
        return;
    }
    const std::array<OpCount, 5> mix{{{Op::CLI, entries},
                                      {Op::C, 2 * entries},
                                      {Op::CH, 2 * entries},
                                      {Op::BC_not_taken, 3 * entries},
                                      {Op::BXLE, entries}}};
    s.charge(mix);
}

void entry_written(emu::Supervisor& s) {
    s.charge(entry_profile);
}

void kinds_compared(emu::Supervisor& s, std::uint64_t kinds) {
    if (kinds == 0) {
        return;
    }
    const std::array<OpCount, 3> mix{
        {{Op::CLI, kinds}, {Op::BC_not_taken, kinds}, {Op::BXLE, kinds}}};
    s.charge(mix);
}

void reference_listed(emu::Supervisor& s) {
    s.charge(reference_profile);
}

void replace_checked(emu::Supervisor& s) {
    s.charge(replace_profile);
}

void fields_tested(emu::Supervisor& s, std::uint64_t fields) {
    if (fields == 0) {
        return;
    }
    const std::array<OpCount, 2> mix{{{Op::CLI, fields}, {Op::BC_not_taken, fields}}};
    s.charge(mix);
}

void hinges_checked(emu::Supervisor& s, std::uint64_t hinges) {
    if (hinges == 0) {
        return;
    }
    const std::array<OpCount, 5> mix{{{Op::LH, 2 * hinges},
                                      {Op::LA, hinges},
                                      {Op::AR, hinges},
                                      {Op::CR, hinges},
                                      {Op::BC_not_taken, hinges}}};
    s.charge(mix);
}

void specific_filled(emu::Supervisor& s, std::uint64_t halfwords) {
    if (halfwords == 0) {
        return;
    }
    const std::array<OpCount, 2> mix{{{Op::LH, halfwords}, {Op::STH, halfwords}}};
    s.charge(mix);
}

void frames_summed(emu::Supervisor& s, std::uint64_t rows) {
    if (rows == 0) {
        return;
    }
    const std::array<OpCount, 3> mix{{{Op::LH, rows}, {Op::AR, rows}, {Op::BXLE, rows}}};
    s.charge(mix);
}

void names_kept(emu::Supervisor& s, std::uint64_t names) {
    if (names == 0) {
        return;
    }
    const std::array<OpCount, 4> mix{
        {{Op::L, names}, {Op::LH, names}, {Op::ST, names}, {Op::STH, names}}};
    s.charge(mix);
}

void values_stored(emu::Supervisor& s, std::uint64_t values) {
    if (values == 0) {
        return;
    }
    const std::array<OpCount, 4> mix{
        {{Op::L, values}, {Op::MH, values}, {Op::AR, values}, {Op::ST, values}}};
    s.charge(mix);
}

} // namespace anim::batch::loader_charges
