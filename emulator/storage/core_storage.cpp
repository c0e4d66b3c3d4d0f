// Main storage of an IBM System/360 Model 44; see core_storage.h.
#include "emulator/storage/core_storage.h"

#include "emulator/core/error.h"
#include "emulator/core/hex_text.h"

#include <algorithm>
#include <string>

namespace emu {

namespace {

std::string hex_address(std::uint32_t address) {
    return hex_constant(address, 6);
}

} // namespace

const char* program_interruption_name(ProgramInterruption code) {
    switch (code) {
    case ProgramInterruption::operation:
        return "operation exception";
    case ProgramInterruption::privileged_operation:
        return "privileged-operation exception";
    case ProgramInterruption::execute:
        return "execute exception";
    case ProgramInterruption::protection:
        return "protection exception";
    case ProgramInterruption::addressing:
        return "addressing exception";
    case ProgramInterruption::specification:
        return "specification exception";
    case ProgramInterruption::data:
        return "data exception";
    case ProgramInterruption::fixed_point_overflow:
        return "fixed-point-overflow exception";
    case ProgramInterruption::fixed_point_divide:
        return "fixed-point-divide exception";
    case ProgramInterruption::exponent_overflow:
        return "exponent-overflow exception";
    case ProgramInterruption::exponent_underflow:
        return "exponent-underflow exception";
    case ProgramInterruption::significance:
        return "significance exception";
    case ProgramInterruption::floating_point_divide:
        return "floating-point-divide exception";
    }
    return "program exception";
}

ProgramCheck::ProgramCheck(ProgramInterruption code, std::uint32_t address, const std::string& what)
    : std::runtime_error("program check, " + std::string(program_interruption_name(code)) +
                         " (code " + std::to_string(static_cast<unsigned>(code)) + ") at " +
                         hex_address(address) + ": " + what),
      m_code(code), m_address(address) {}

CoreStorage::CoreStorage(std::uint32_t size_bytes) {
    if (std::find(model44_sizes.begin(), model44_sizes.end(), size_bytes) == model44_sizes.end()) {
        throw ConfigError("storage size " + std::to_string(size_bytes) +
                          " bytes: a Model 44 has 32768, 65536, 131072 or 262144 bytes "
                          "(32K, 64K, 128K, 256K)");
    }
    m_bytes.assign(size_bytes, 0);
    m_keys.assign(size_bytes / protection_block_bytes, 0);
    m_stamps.assign(size_bytes / protection_block_bytes, 0);
}

void CoreStorage::check(std::uint32_t address, std::uint32_t length,
                        std::uint32_t alignment) const {
    if (address % alignment != 0) {
        throw ProgramCheck(ProgramInterruption::specification, address,
                           std::to_string(length) + "-byte operand not on a " +
                               std::to_string(alignment) + "-byte boundary");
    }
    if (address > 0xFFFFFF || address >= size() || length > size() - address) {
        throw ProgramCheck(ProgramInterruption::addressing, address,
                           std::to_string(length) + "-byte operand past the end of " +
                               std::to_string(size()) + "-byte storage");
    }
}

bool CoreStorage::store_permitted(std::uint32_t address, std::uint8_t access_key) const {
    if (!m_protection || access_key == 0) {
        return true;
    }
    return m_keys[address / protection_block_bytes] == access_key;
}

void CoreStorage::check_store(std::uint32_t address, std::uint32_t length, std::uint8_t key) const {
    if (!m_protection || key == 0 || length == 0) {
        return;
    }
    for (std::uint32_t block = address / protection_block_bytes;
         block <= (address + length - 1) / protection_block_bytes; ++block) {
        if (m_keys[block] != key) {
            throw ProgramCheck(ProgramInterruption::protection,
                               std::max(address, block * protection_block_bytes),
                               "store with key " + std::to_string(key) + " into a block of key " +
                                   std::to_string(m_keys[block]));
        }
    }
}

std::uint8_t CoreStorage::load_u8(std::uint32_t address) const {
    check(address, 1, 1);
    return m_bytes[address];
}

std::uint16_t CoreStorage::load_u16(std::uint32_t address) const {
    check(address, 2, 2);
    return static_cast<std::uint16_t>((m_bytes[address] << 8) | m_bytes[address + 1]);
}

std::uint32_t CoreStorage::load_u32(std::uint32_t address) const {
    check(address, 4, 4);
    std::uint32_t value = 0;
    for (std::uint32_t i = 0; i < 4; ++i) {
        value = (value << 8) | m_bytes[address + i];
    }
    return value;
}

std::uint64_t CoreStorage::load_u64(std::uint32_t address) const {
    check(address, 8, 8);
    std::uint64_t value = 0;
    for (std::uint32_t i = 0; i < 8; ++i) {
        value = (value << 8) | m_bytes[address + i];
    }
    return value;
}

void CoreStorage::load_bytes(std::uint32_t address, std::span<std::uint8_t> out) const {
    check(address, static_cast<std::uint32_t>(out.size()), 1);
    std::copy_n(m_bytes.begin() + address, out.size(), out.begin());
}

void CoreStorage::store_u8(std::uint32_t address, std::uint8_t value, std::uint8_t key) {
    check(address, 1, 1);
    check_store(address, 1, key);
    stamp(address, 1);
    m_bytes[address] = value;
}

void CoreStorage::store_u16(std::uint32_t address, std::uint16_t value, std::uint8_t key) {
    check(address, 2, 2);
    check_store(address, 2, key);
    stamp(address, 2);
    m_bytes[address] = static_cast<std::uint8_t>(value >> 8);
    m_bytes[address + 1] = static_cast<std::uint8_t>(value);
}

void CoreStorage::store_u32(std::uint32_t address, std::uint32_t value, std::uint8_t key) {
    check(address, 4, 4);
    check_store(address, 4, key);
    stamp(address, 4);
    for (std::uint32_t i = 0; i < 4; ++i) {
        m_bytes[address + i] = static_cast<std::uint8_t>(value >> (8 * (3 - i)));
    }
}

void CoreStorage::store_u64(std::uint32_t address, std::uint64_t value, std::uint8_t key) {
    check(address, 8, 8);
    check_store(address, 8, key);
    stamp(address, 8);
    for (std::uint32_t i = 0; i < 8; ++i) {
        m_bytes[address + i] = static_cast<std::uint8_t>(value >> (8 * (7 - i)));
    }
}

void CoreStorage::store_bytes(std::uint32_t address, std::span<const std::uint8_t> bytes,
                              std::uint8_t key) {
    const auto length = static_cast<std::uint32_t>(bytes.size());
    check(address, length, 1);
    check_store(address, length, key);
    stamp(address, length);
    std::copy(bytes.begin(), bytes.end(), m_bytes.begin() + address);
}

void CoreStorage::fill(std::uint32_t address, std::uint32_t length, std::uint8_t value,
                       std::uint8_t key) {
    check(address, length, 1);
    check_store(address, length, key);
    stamp(address, length);
    std::fill_n(m_bytes.begin() + address, length, value);
}

std::span<const std::uint8_t> CoreStorage::view(std::uint32_t address, std::uint32_t length) const {
    check(address, length, 1);
    return std::span<const std::uint8_t>(m_bytes).subspan(address, length);
}

void CoreStorage::set_key(std::uint32_t address, std::uint8_t key) {
    check(address, 1, 1);
    if (key > 15) {
        throw ConfigError("storage key " + std::to_string(key) + " for block at " +
                          hex_address(address) + ": keys are 0 to 15");
    }
    m_keys[address / protection_block_bytes] = key;
}

void CoreStorage::stamp(std::uint32_t address, std::uint32_t length) {
    if (length == 0) {
        return;
    }
    ++m_store_count;
    for (std::uint32_t block = address / protection_block_bytes;
         block <= (address + length - 1) / protection_block_bytes; ++block) {
        m_stamps[block] = m_store_count;
    }
}

bool CoreStorage::stored_since(std::uint32_t address, std::uint32_t length,
                               std::uint64_t since) const {
    check(address, length, 1);
    if (length == 0) {
        return false;
    }
    for (std::uint32_t block = address / protection_block_bytes;
         block <= (address + length - 1) / protection_block_bytes; ++block) {
        if (m_stamps[block] > since) {
            return true;
        }
    }
    return false;
}

std::uint8_t CoreStorage::key_of(std::uint32_t address) const {
    check(address, 1, 1);
    return m_keys[address / protection_block_bytes];
}

void CoreStorage::serialize(StateArchive& archive) {
    archive.tag("CORE", 1);
    auto size_bytes = size();
    archive.io(size_bytes);
    if (archive.loading() && size_bytes != size()) {
        throw StateError("snapshot holds " + std::to_string(size_bytes) +
                         "-byte storage; this installation has " + std::to_string(size()));
    }
    archive.io(m_bytes);
    archive.io(m_keys);
    archive.io(m_protection);
    if (archive.loading()) {
        // Every block counts as stored into: what was verified before the load is not known.
        ++m_store_count;
        std::fill(m_stamps.begin(), m_stamps.end(), m_store_count);
    }
}

} // namespace emu
