// The array routines' hand-charged work; see core_charges.h.
#include "animsys/core/core_charges.h"

#include "animsys/core/array_area.h"
#include "emulator/supervisor/charged_core.h"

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

void name_search(const ArrayArea& area, std::uint64_t rows) {
    if (rows == 0) {
        return;
    }
    const std::array<OpCount, 4> per_row{
        {{Op::C, rows}, {Op::CH, rows}, {Op::BC_not_taken, 2 * rows}, {Op::BXLE, rows}}};
    area.supervisor().charge(per_row);
}

void field_check(const ArrayArea& area, std::uint64_t rows) {
    if (rows == 0) {
        return;
    }
    const std::array<OpCount, 4> per_row{
        {{Op::LH, rows}, {Op::CH, rows}, {Op::BC_not_taken, rows}, {Op::BXLE, rows}}};
    area.supervisor().charge(per_row);
}

} // namespace anim::charges
