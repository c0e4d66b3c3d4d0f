// Core storage as a 360/44 program reaches it, every access charged on the Model 44 cost model
// (docs/cost-model.md, "Charged core access"). Host code that reads and writes the animation
// system's data through this view cannot forget to charge: a halfword load is an LH, a store an
// STH, a fullword L or ST, a byte IC or STC, a compare of storage with a register C, CH or CLI
// followed by its BC, and the closing branch of a loop a BXLE (the instructions of
// cost_model.h). The base Model 44 has no SS instructions (no MVC, no CLC, no XC; IBM, cited in
// docs/cost-model.md), so a block move is the loop a 44 programmer wrote instead: L, ST, BXLE a
// fullword when both ends are on word boundaries, IC, STC, BXLE a byte otherwise, after four LA
// that set up the loop's registers. Every charge goes through Supervisor::charge, so the clock
// (and the devices) run on by it.
#pragma once

#include "emulator/cpu/cost_model.h"
#include "emulator/storage/core_storage.h"
#include "emulator/supervisor/supervisor.h"

#include <array>
#include <cstdint>
#include <span>

namespace emu {

class ChargedCore {
public:
    explicit ChargedCore(Supervisor& supervisor)
        : m_supervisor(supervisor), m_storage(supervisor.storage()) {}

    Supervisor& supervisor() { return m_supervisor; }
    const CoreStorage& storage() const { return m_storage; }

    // Loads into a register: IC, LH, L. The operand checks (alignment, address) are the
    // storage's (a ProgramCheck), made before anything is charged.
    std::uint8_t load_u8(std::uint32_t address);
    std::uint16_t load_u16(std::uint32_t address);
    std::uint32_t load_u32(std::uint32_t address);
    // Stores from a register: STC, STH, ST.
    void store_u8(std::uint32_t address, std::uint8_t value);
    void store_u16(std::uint32_t address, std::uint16_t value);
    void store_u32(std::uint32_t address, std::uint32_t value);

    // Compares of storage with a value the program holds (CLI for a byte, CH and C with the
    // value in a register), each followed by the branch that leaves the line when they differ:
    // BC taken on a difference, not taken when equal.
    bool equal_u8(std::uint32_t address, std::uint8_t value);
    bool equal_u16(std::uint32_t address, std::uint16_t value);
    bool equal_u32(std::uint32_t address, std::uint32_t value);
    // TM and its BC: true when any bit of the mask is on (taken), false when all are off.
    bool any_bits(std::uint32_t address, std::uint8_t mask);

    // The closing branch of a loop, once for each pass (BXLE).
    void loop_pass(std::uint64_t passes = 1);

    // Block moves without MVC (see the file comment). `to` and `from` may overlap only when
    // `to` is below `from` (the loop runs forward).
    void move(std::uint32_t to, std::uint32_t from, std::uint32_t length);
    // A move between core and a field of the program (host bytes standing for the program's
    // own storage, at a word boundary): the same loop.
    void load_bytes(std::uint32_t address, std::span<std::uint8_t> out);
    void store_bytes(std::uint32_t address, std::span<const std::uint8_t> bytes);
    // Clearing storage: ST of a register a word (STC a byte at the ends), BXLE, after two LA.
    void fill(std::uint32_t address, std::uint32_t length, std::uint8_t value);

    // What move() charges for `length` bytes: word_aligned when both ends are on fullword
    // boundaries. The time of it on the supervisor's model.
    static std::array<OpCount, 6> move_profile(std::uint32_t length, bool word_aligned);
    Ticks move_ns(std::uint32_t length, bool word_aligned) const;
    // Charges a move of `length` bytes whose bytes are carried by the host (a block the channel
    // read that the program moves between its buffers).
    Ticks charge_move(std::uint32_t length, bool word_aligned);

private:
    Supervisor& m_supervisor;
    CoreStorage& m_storage;
};

} // namespace emu
