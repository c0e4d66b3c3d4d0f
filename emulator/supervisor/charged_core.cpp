// Charged core access; see charged_core.h and docs/cost-model.md, "Charged core access".
#include "emulator/supervisor/charged_core.h"

#include <algorithm>

namespace emu {

namespace {

// The compare's branch: it leaves the line (taken) when the operands differ.
Op branch_of(bool equal) {
    return equal ? Op::BC_not_taken : Op::BC_taken;
}

} // namespace

std::uint8_t ChargedCore::load_u8(std::uint32_t address) {
    const std::uint8_t value = m_storage.load_u8(address);
    m_supervisor.charge(Op::IC);
    return value;
}

std::uint16_t ChargedCore::load_u16(std::uint32_t address) {
    const std::uint16_t value = m_storage.load_u16(address);
    m_supervisor.charge(Op::LH);
    return value;
}

std::uint32_t ChargedCore::load_u32(std::uint32_t address) {
    const std::uint32_t value = m_storage.load_u32(address);
    m_supervisor.charge(Op::L);
    return value;
}

void ChargedCore::store_u8(std::uint32_t address, std::uint8_t value) {
    m_storage.store_u8(address, value);
    m_supervisor.charge(Op::STC);
}

void ChargedCore::store_u16(std::uint32_t address, std::uint16_t value) {
    m_storage.store_u16(address, value);
    m_supervisor.charge(Op::STH);
}

void ChargedCore::store_u32(std::uint32_t address, std::uint32_t value) {
    m_storage.store_u32(address, value);
    m_supervisor.charge(Op::ST);
}

bool ChargedCore::equal_u8(std::uint32_t address, std::uint8_t value) {
    const bool equal = m_storage.load_u8(address) == value;
    const std::array<OpCount, 2> ops{OpCount{Op::CLI, 1}, OpCount{branch_of(equal), 1}};
    m_supervisor.charge(ops);
    return equal;
}

bool ChargedCore::equal_u16(std::uint32_t address, std::uint16_t value) {
    const bool equal = m_storage.load_u16(address) == value;
    const std::array<OpCount, 2> ops{OpCount{Op::CH, 1}, OpCount{branch_of(equal), 1}};
    m_supervisor.charge(ops);
    return equal;
}

bool ChargedCore::equal_u32(std::uint32_t address, std::uint32_t value) {
    const bool equal = m_storage.load_u32(address) == value;
    const std::array<OpCount, 2> ops{OpCount{Op::C, 1}, OpCount{branch_of(equal), 1}};
    m_supervisor.charge(ops);
    return equal;
}

bool ChargedCore::any_bits(std::uint32_t address, std::uint8_t mask) {
    const bool on = (m_storage.load_u8(address) & mask) != 0;
    const std::array<OpCount, 2> ops{OpCount{Op::TM, 1},
                                     OpCount{on ? Op::BC_taken : Op::BC_not_taken, 1}};
    m_supervisor.charge(ops);
    return on;
}

void ChargedCore::loop_pass(std::uint64_t passes) {
    m_supervisor.charge(Op::BXLE, passes);
}

std::array<OpCount, 6> ChargedCore::move_profile(std::uint32_t length, bool word_aligned) {
    if (length == 0) {
        return {};
    }
    if (!word_aligned) {
        // IC, STC, BXLE a byte.
        return {OpCount{Op::LA, 4},        OpCount{Op::L, 0},       OpCount{Op::ST, 0},
                OpCount{Op::BXLE, length}, OpCount{Op::IC, length}, OpCount{Op::STC, length}};
    }
    // L, ST, BXLE a word; the last one to three bytes IC and STC in line.
    const std::uint32_t words = length / 4;
    const std::uint32_t tail = length % 4;
    return {OpCount{Op::LA, 4},       OpCount{Op::L, words}, OpCount{Op::ST, words},
            OpCount{Op::BXLE, words}, OpCount{Op::IC, tail}, OpCount{Op::STC, tail}};
}

Ticks ChargedCore::move_ns(std::uint32_t length, bool word_aligned) const {
    return m_supervisor.cpu().model().cost_of(move_profile(length, word_aligned));
}

Ticks ChargedCore::charge_move(std::uint32_t length, bool word_aligned) {
    return m_supervisor.charge(move_profile(length, word_aligned));
}

void ChargedCore::move(std::uint32_t to, std::uint32_t from, std::uint32_t length) {
    if (length == 0) {
        return;
    }
    // Checked first (a ProgramCheck names the address), so a refused move charges nothing.
    (void)m_storage.view(from, length);
    (void)m_storage.view(to, length);
    for (std::uint32_t i = 0; i < length; ++i) {
        m_storage.store_u8(to + i, m_storage.load_u8(from + i));
    }
    charge_move(length, to % 4 == 0 && from % 4 == 0);
}

void ChargedCore::load_bytes(std::uint32_t address, std::span<std::uint8_t> out) {
    const auto length = static_cast<std::uint32_t>(out.size());
    if (length == 0) {
        return;
    }
    m_storage.load_bytes(address, out);
    charge_move(length, address % 4 == 0);
}

void ChargedCore::store_bytes(std::uint32_t address, std::span<const std::uint8_t> bytes) {
    const auto length = static_cast<std::uint32_t>(bytes.size());
    if (length == 0) {
        return;
    }
    m_storage.store_bytes(address, bytes);
    charge_move(length, address % 4 == 0);
}

void ChargedCore::fill(std::uint32_t address, std::uint32_t length, std::uint8_t value) {
    if (length == 0) {
        return;
    }
    m_storage.fill(address, length, value);
    // STC up to the first word boundary, ST and BXLE a word, STC after the last.
    const std::uint32_t head = std::min(length, (4 - address % 4) % 4);
    const std::uint32_t words = (length - head) / 4;
    const std::uint32_t tail = length - head - 4 * words;
    const std::array<OpCount, 4> ops{OpCount{Op::LA, 2}, OpCount{Op::ST, words},
                                     OpCount{Op::BXLE, words}, OpCount{Op::STC, head + tail}};
    m_supervisor.charge(ops);
}

} // namespace emu
