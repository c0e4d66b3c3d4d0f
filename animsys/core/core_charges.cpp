// The array routines' hand-charged work; see core_charges.h.
#include "animsys/core/core_charges.h"

#include "animsys/core/array_area.h"
#include "emulator/supervisor/charged_core.h"
#include "emulator/supervisor/supervisor.h"

#include <array>

namespace anim::charges {

namespace {

using emu::Op;
using emu::OpCount;

constexpr std::array<OpCount, 3> header_profile{{{Op::LH, 4}, {Op::CH, 2}, {Op::BC_not_taken, 2}}};
constexpr std::array<OpCount, 2> address_profile{{{Op::MH, 1}, {Op::AR, 1}}};

} // namespace

void header(const ArrayArea& area) {
    area.supervisor().charge(header_profile);
}

void row_store(const ArrayArea& area, std::uint32_t bytes) {
    emu::Supervisor& s = area.supervisor();
    s.charge(address_profile);
    emu::ChargedCore(s).charge_move(bytes, bytes % 4 == 0);
}

void copy_out(const ArrayArea& area, std::uint32_t bytes) {
    emu::ChargedCore(area.supervisor()).charge_move(bytes, true);
}

void copy_in(const ArrayArea& area, std::uint32_t bytes) {
    copy_out(area, bytes);
}

void name_search(const ArrayArea& area, std::uint64_t rows) {
    names_compared(area.supervisor(), rows);
}

void field_check(const ArrayArea& area, std::uint64_t rows) {
    if (rows == 0) {
        return;
    }
    const std::array<OpCount, 4> per_row{
        {{Op::LH, rows}, {Op::CH, rows}, {Op::BC_not_taken, rows}, {Op::BXLE, rows}}};
    area.supervisor().charge(per_row);
}

namespace {

// A sequence entry's slots: two in the primary row, three in each continuation row.
constexpr std::uint64_t slots_of(std::uint64_t rows) {
    return 3 * rows - 1;
}

} // namespace

void sequence_decode(emu::Supervisor& supervisor, std::uint64_t rows) {
    const std::uint64_t more = rows - 1;
    const std::uint64_t slots = slots_of(rows);
    const std::array<OpCount, 10> mix{{{Op::IC, 2},
                                       {Op::CLI, 1 + 2 * more + slots},
                                       {Op::SLL, 1},
                                       {Op::L, 1 + slots},
                                       {Op::LTR, 1},
                                       {Op::CH, 1},
                                       {Op::BC_not_taken, 4 + 2 * more + slots},
                                       {Op::LH, slots},
                                       {Op::ST, slots},
                                       {Op::STH, slots}}};
    supervisor.charge(mix);
}

void sequence_encode(emu::Supervisor& supervisor, std::uint64_t rows) {
    const std::uint64_t more = rows - 1;
    const std::uint64_t slots = slots_of(rows);
    const std::array<OpCount, 11> mix{{{Op::STC, 2 + more},
                                       {Op::IC, 1},
                                       {Op::L, 1 + slots},
                                       {Op::LTR, 1},
                                       {Op::CH, 1},
                                       {Op::BC_not_taken, 3 + slots},
                                       {Op::MVI, more},
                                       {Op::LH, slots},
                                       {Op::ST, slots},
                                       {Op::STH, slots},
                                       {Op::CLI, slots}}};
    supervisor.charge(mix);
}

void names_compared(emu::Supervisor& supervisor, std::uint64_t names) {
    if (names == 0) {
        return;
    }
    const std::array<OpCount, 4> mix{
        {{Op::C, names}, {Op::CH, names}, {Op::BC_not_taken, 2 * names}, {Op::BXLE, names}}};
    supervisor.charge(mix);
}

void rows_listed(emu::Supervisor& supervisor, std::uint64_t rows, std::uint64_t kept) {
    if (rows == 0) {
        return;
    }
    const std::array<OpCount, 8> mix{{{Op::IC, rows},
                                      {Op::CLI, rows},
                                      {Op::BC_not_taken, rows},
                                      {Op::BXLE, rows},
                                      {Op::L, kept},
                                      {Op::LH, kept},
                                      {Op::ST, kept},
                                      {Op::STH, kept}}};
    supervisor.charge(mix);
}

void item_check(emu::Supervisor& supervisor, const ItemExamined& e) {
    const std::uint64_t directory = e.frames == 0 ? 0 : 1;
    const std::array<OpCount, 12> mix{
        {{Op::LH, 2 * directory + 2 * e.headers + 2 * e.trees + 5 * e.arrays + e.upic_rows},
         {Op::L, directory + e.frames + e.trees + 2 * e.upic_rows},
         {Op::CH, 3 * directory + 2 * e.headers + 7 * e.arrays + e.upic_rows},
         {Op::CR, 2 * directory + e.frames + 2 * e.trees},
         {Op::CLR, 2 * e.frames},
         {Op::LR, e.frames},
         {Op::LTR, e.trees + e.arrays},
         {Op::IC, e.tree_rows},
         {Op::CLI, e.tree_rows},
         {Op::N, 4 * e.upic_rows},
         {Op::BC_not_taken, 5 * directory + 3 * e.frames + 2 * e.headers + 4 * e.trees +
                                e.tree_rows + 8 * e.arrays + 6 * e.upic_rows},
         {Op::BXLE, e.frames + e.tree_rows + e.upic_rows}}};
    supervisor.charge(mix);
}

} // namespace anim::charges
