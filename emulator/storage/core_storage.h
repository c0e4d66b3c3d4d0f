// Main storage of an IBM System/360 Model 44.
// Follows the System/360 Principles of Operation (A22-6821), "Storage" and "Information Formats":
// byte addressed, 24-bit addresses, big-endian halfwords, fullwords and doublewords on integral
// boundaries (a misaligned operand is a specification exception, an address past the installed
// size an addressing exception), and optional storage protection by 4-bit keys on 2,048-byte
// blocks. The Model 44 was sold with 32K, 64K, 128K or 256K bytes (IBM fact sheet, 1965; see
// docs/faithfulness.md).
#pragma once

#include "emulator/core/state_archive.h"
#include "emulator/storage/program_check.h"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace emu {

class CoreStorage {
public:
    static constexpr std::array<std::uint32_t, 4> model44_sizes{32'768, 65'536, 131'072, 262'144};
    static constexpr std::uint32_t default_size = 262'144;
    static constexpr std::uint32_t protection_block_bytes = 2'048;

    // Throws ConfigError for a size the Model 44 was not sold with.
    explicit CoreStorage(std::uint32_t size_bytes = default_size);

    std::uint32_t size() const { return static_cast<std::uint32_t>(m_bytes.size()); }

    std::uint8_t load_u8(std::uint32_t address) const;
    std::uint16_t load_u16(std::uint32_t address) const;
    std::uint32_t load_u32(std::uint32_t address) const;
    std::uint64_t load_u64(std::uint32_t address) const;
    void load_bytes(std::uint32_t address, std::span<std::uint8_t> out) const;

    // Stores check the protection key when the feature is on (key 0 stores anywhere).
    void store_u8(std::uint32_t address, std::uint8_t value, std::uint8_t key = 0);
    void store_u16(std::uint32_t address, std::uint16_t value, std::uint8_t key = 0);
    void store_u32(std::uint32_t address, std::uint32_t value, std::uint8_t key = 0);
    void store_u64(std::uint32_t address, std::uint64_t value, std::uint8_t key = 0);
    void store_bytes(std::uint32_t address, std::span<const std::uint8_t> bytes,
                     std::uint8_t key = 0);
    void fill(std::uint32_t address, std::uint32_t length, std::uint8_t value,
              std::uint8_t key = 0);

    // A read-only window for dumps and tests; throws ProgramCheck(addressing) past the end.
    std::span<const std::uint8_t> view(std::uint32_t address, std::uint32_t length) const;

    // Storage protection (an optional Model 44 feature).
    void set_protection(bool installed) { m_protection = installed; }
    bool protection() const { return m_protection; }
    void set_key(std::uint32_t address, std::uint8_t key);
    std::uint8_t key_of(std::uint32_t address) const;
    // True when a store with access_key may change the byte at address.
    bool store_permitted(std::uint32_t address, std::uint8_t access_key) const;

    // A host-side meter, not a 360 facility: every store advances a count and stamps the
    // 2,048-byte blocks it touched, so a checker (the overlay supervisor verifying a segment's
    // code) can tell cheaply whether anything was stored into a range since it last looked.
    std::uint64_t store_count() const { return m_store_count; }
    bool stored_since(std::uint32_t address, std::uint32_t length, std::uint64_t since) const;

    void serialize(StateArchive& archive);

private:
    void stamp(std::uint32_t address, std::uint32_t length);
    void check(std::uint32_t address, std::uint32_t length, std::uint32_t alignment) const;
    void check_store(std::uint32_t address, std::uint32_t length, std::uint8_t key) const;

    std::vector<std::uint8_t> m_bytes;
    std::vector<std::uint8_t> m_keys;
    bool m_protection = false;
    std::vector<std::uint64_t> m_stamps; // per block: the store count of its last store
    std::uint64_t m_store_count = 0;
};

} // namespace emu
