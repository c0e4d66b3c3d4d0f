// Main storage of the Model 44: installed sizes, big-endian operands on integral boundaries,
// specification and addressing exceptions, protection keys and snapshots (Principles of
// Operation A22-6821, "Storage" and "Information Formats").
#include "emulator/core/error.h"
#include "emulator/core/state_archive.h"
#include "emulator/storage/core_storage.h"

#include <cstdint>
#include <functional>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace emu {
namespace {

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

// Runs the access and checks that it takes the given program interruption at the given address,
// with the address in the message as the 360 writes it (X'hhhhhh').
void expect_program_check(const std::function<void()>& access, ProgramInterruption code,
                          std::uint32_t address, const std::string& hex) {
    try {
        access();
        ADD_FAILURE() << "no program check at " << hex;
    } catch (const ProgramCheck& check) {
        EXPECT_EQ(check.code(), code) << check.what();
        EXPECT_EQ(check.address(), address) << check.what();
        EXPECT_TRUE(contains(check.what(), hex)) << check.what();
        EXPECT_TRUE(contains(check.what(), program_interruption_name(code))) << check.what();
    }
}

TEST(CoreStorage, AcceptsTheFourModel44Sizes) {
    for (const std::uint32_t size : {32'768u, 65'536u, 131'072u, 262'144u}) {
        const CoreStorage storage(size);
        EXPECT_EQ(storage.size(), size);
        EXPECT_EQ(storage.load_u8(size - 1), 0);
    }
    EXPECT_EQ(CoreStorage().size(), 262'144u);
}

TEST(CoreStorage, RejectsOtherSizesWithAConfigErrorNamingTheSize) {
    for (const std::uint32_t size : {100'000u, 0u, 65'537u}) {
        try {
            const CoreStorage storage(size);
            ADD_FAILURE() << "size " << size << " accepted";
        } catch (const ConfigError& error) {
            EXPECT_TRUE(contains(error.what(), "storage size " + std::to_string(size) + " bytes"))
                << error.what();
        }
    }
}

TEST(CoreStorage, HalfwordsFullwordsAndDoublewordsAreBigEndian) {
    CoreStorage storage(65'536);
    storage.store_u16(0x100, 0x1234);
    storage.store_u32(0x104, 0x89AB'CDEF);
    storage.store_u64(0x108, 0x0123'4567'89AB'CDEFULL);

    const auto view = storage.view(0x100, 16);
    EXPECT_EQ(std::vector<std::uint8_t>(view.begin(), view.end()),
              (std::vector<std::uint8_t>{0x12, 0x34, 0, 0, 0x89, 0xAB, 0xCD, 0xEF, 0x01, 0x23, 0x45,
                                         0x67, 0x89, 0xAB, 0xCD, 0xEF}));
    EXPECT_EQ(storage.load_u16(0x100), 0x1234);
    EXPECT_EQ(storage.load_u32(0x104), 0x89AB'CDEFu);
    EXPECT_EQ(storage.load_u64(0x108), 0x0123'4567'89AB'CDEFULL);
    EXPECT_EQ(storage.load_u32(0x108), 0x0123'4567u); // the high-order half comes first
    EXPECT_EQ(storage.load_u16(0x10E), 0xCDEF);
    EXPECT_EQ(storage.load_u8(0x105), 0xAB);
}

TEST(CoreStorage, ByteStringsFillAndViewWorkOnAnyBoundary) {
    CoreStorage storage(32'768);
    storage.store_bytes(0x201, std::vector<std::uint8_t>{1, 2, 3});
    storage.fill(0x204, 3, 0x40);
    std::vector<std::uint8_t> out(7);
    storage.load_bytes(0x201, out);
    EXPECT_EQ(out, (std::vector<std::uint8_t>{1, 2, 3, 0x40, 0x40, 0x40, 0}));
    storage.store_u8(0x7FFF, 0xFF);
    EXPECT_EQ(storage.view(0x7FFF, 1)[0], 0xFF);
}

TEST(CoreStorage, MisalignedOperandsAreSpecificationExceptionsNamingTheAddress) {
    CoreStorage storage(65'536);
    const auto spec = ProgramInterruption::specification;
    expect_program_check([&] { (void)storage.load_u16(3); }, spec, 3, "X'000003'");
    expect_program_check([&] { (void)storage.load_u32(0x102); }, spec, 0x102, "X'000102'");
    expect_program_check([&] { (void)storage.load_u64(0x1004); }, spec, 0x1004, "X'001004'");
    expect_program_check([&] { storage.store_u16(0xABCD, 1); }, spec, 0xABCD, "X'00ABCD'");
    expect_program_check([&] { storage.store_u32(6, 1); }, spec, 6, "X'000006'");
    expect_program_check([&] { storage.store_u64(12, 1); }, spec, 12, "X'00000C'");
    EXPECT_EQ(storage.load_u64(0), 0u); // nothing was stored
    EXPECT_EQ(storage.load_u16(0xABCC), 0u);
}

TEST(CoreStorage, AddressesPastTheEndAreAddressingExceptions) {
    CoreStorage storage(65'536);
    const auto addr = ProgramInterruption::addressing;
    expect_program_check([&] { (void)storage.load_u8(0x10000); }, addr, 0x10000, "X'010000'");
    expect_program_check([&] { (void)storage.load_u32(0x10000); }, addr, 0x10000, "X'010000'");
    expect_program_check([&] { storage.store_u64(0x3FFF8, 0); }, addr, 0x3FFF8, "X'03FFF8'");
    expect_program_check([&] { (void)storage.view(0xFFFF, 2); }, addr, 0xFFFF, "X'00FFFF'");
    expect_program_check(
        [&] {
            std::vector<std::uint8_t> out(8);
            storage.load_bytes(0xFFFA, out);
        },
        addr, 0xFFFA, "X'00FFFA'");
    expect_program_check([&] { storage.fill(0xFFF0, 0x20, 1); }, addr, 0xFFF0, "X'00FFF0'");
    EXPECT_EQ(storage.load_u8(0xFFF0), 0); // the fill did not begin
    // Specification is found before addressing.
    expect_program_check([&] { (void)storage.load_u32(0x10002); },
                         ProgramInterruption::specification, 0x10002, "X'010002'");
    // The last doubleword is inside.
    storage.store_u64(0xFFF8, 0x1122'3344'5566'7788ULL);
    EXPECT_EQ(storage.load_u64(0xFFF8), 0x1122'3344'5566'7788ULL);
}

TEST(CoreStorage, ProtectionKeysGuardStoresInTwoKilobyteBlocks) {
    CoreStorage storage(65'536);
    storage.set_protection(true);
    storage.set_key(0x0800, 5); // the block X'000800'-X'000FFF'
    EXPECT_EQ(storage.key_of(0x0FFF), 5);
    EXPECT_EQ(storage.key_of(0x1000), 0);

    storage.store_u8(0x0800, 1, 5); // matching key
    storage.store_u8(0x0801, 2, 0); // key 0 stores anywhere
    EXPECT_EQ(storage.load_u16(0x0800), 0x0102);
    const auto prot = ProgramInterruption::protection;
    expect_program_check([&] { storage.store_u8(0x0900, 9, 6); }, prot, 0x0900, "X'000900'");
    expect_program_check([&] { storage.store_u32(0x0100, 9, 5); }, prot, 0x0100, "X'000100'");
    // A store across blocks names the first byte it may not change.
    expect_program_check(
        [&] {
            storage.store_bytes(0x0FFE, std::vector<std::uint8_t>{1, 2, 3, 4}, 5);
        },
        prot, 0x1000, "X'001000'");
    EXPECT_EQ(storage.load_u16(0x0FFE), 0); // nothing of it was stored
    EXPECT_TRUE(storage.store_permitted(0x0800, 5));
    EXPECT_TRUE(storage.store_permitted(0x0800, 0));
    EXPECT_FALSE(storage.store_permitted(0x0800, 4));
    EXPECT_EQ(storage.load_u8(0x0800), 1); // fetches are not protected

    storage.set_protection(false);
    storage.store_u8(0x0900, 9, 6);
    EXPECT_EQ(storage.load_u8(0x0900), 9);
    EXPECT_TRUE(storage.store_permitted(0x0800, 4));
}

TEST(CoreStorage, KeysAreFourBits) {
    CoreStorage storage(65'536);
    try {
        storage.set_key(0x1000, 16);
        ADD_FAILURE() << "key 16 accepted";
    } catch (const ConfigError& error) {
        EXPECT_TRUE(contains(error.what(), "X'001000'")) << error.what();
    }
    storage.set_key(0x1000, 15);
    EXPECT_EQ(storage.key_of(0x17FF), 15);
}

TEST(CoreStorage, SnapshotRoundTripKeepsBytesKeysAndProtection) {
    CoreStorage storage(65'536);
    storage.store_u64(0x2000, 0xC1C2'C3C4'C5C6'C7C8ULL);
    storage.set_key(0x4000, 7);
    storage.set_protection(true);
    auto save = StateArchive::for_save();
    storage.serialize(save);

    CoreStorage restored(65'536);
    auto load = StateArchive::for_load(save.bytes());
    restored.serialize(load);

    EXPECT_TRUE(load.at_end());
    EXPECT_EQ(restored.load_u64(0x2000), 0xC1C2'C3C4'C5C6'C7C8ULL);
    EXPECT_EQ(restored.key_of(0x4000), 7);
    EXPECT_TRUE(restored.protection());
    auto again = StateArchive::for_save();
    restored.serialize(again);
    EXPECT_EQ(again.bytes(), save.bytes());
}

TEST(CoreStorage, SnapshotOfAnotherSizeIsRefused) {
    CoreStorage big(131'072);
    auto save = StateArchive::for_save();
    big.serialize(save);
    CoreStorage small(65'536);
    auto load = StateArchive::for_load(save.bytes());
    try {
        small.serialize(load);
        ADD_FAILURE() << "a 128K snapshot loaded into 64K";
    } catch (const StateError& error) {
        EXPECT_TRUE(contains(error.what(), "131072")) << error.what();
        EXPECT_TRUE(contains(error.what(), "65536")) << error.what();
    }
}

} // namespace
} // namespace emu
