// Snapshot archives: round trips, the big-endian byte layout, and refusing a snapshot of another
// layout or a cut-off one with the byte offset in the message.
#include "emulator/core/state_archive.h"

#include <cstdint>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace emu {
namespace {

enum class Colour : std::uint16_t { red = 1, green = 0x0203 };
enum class Small : std::uint8_t { a = 0, b = 0xFE };

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

// Saves (or loads) the same fields in the same order, as every component's serialize() does.
struct Fields {
    std::uint8_t u8 = 0;
    std::uint16_t u16 = 0;
    std::uint32_t u32 = 0;
    std::uint64_t u64 = 0;
    std::int8_t i8 = 0;
    std::int16_t i16 = 0;
    std::int32_t i32 = 0;
    std::int64_t i64 = 0;
    Colour colour = Colour::red;
    Small small = Small::a;
    bool yes = false;
    bool no = true;
    std::vector<std::uint16_t> halves;
    std::vector<std::uint8_t> empty{9};
    std::string text;
    std::string blank = "x";

    void serialize(StateArchive& archive) {
        archive.tag("TEST", 3);
        archive.io(u8);
        archive.io(u16);
        archive.io(u32);
        archive.io(u64);
        archive.io(i8);
        archive.io(i16);
        archive.io(i32);
        archive.io(i64);
        archive.io(colour);
        archive.io(small);
        archive.io(yes);
        archive.io(no);
        archive.io(halves);
        archive.io(empty);
        archive.io(text);
        archive.io(blank);
    }
};

TEST(StateArchive, RoundTripsIntegersEnumsBoolsVectorsAndStrings) {
    Fields saved;
    saved.u8 = 0xFF;
    saved.u16 = 0xBEEF;
    saved.u32 = 0xDEAD'BEEF;
    saved.u64 = 0x0123'4567'89AB'CDEFULL;
    saved.i8 = -128;
    saved.i16 = -2;
    saved.i32 = -123'456;
    saved.i64 = -9'000'000'000'000LL;
    saved.colour = Colour::green;
    saved.small = Small::b;
    saved.yes = true;
    saved.no = false;
    saved.halves = {1, 0x8000, 0xFFFF};
    saved.empty = {};
    saved.text = "HELLO, 360";
    saved.blank = "";
    auto save = StateArchive::for_save();
    EXPECT_FALSE(save.loading());
    saved.serialize(save);

    Fields loaded;
    auto load = StateArchive::for_load(save.bytes());
    EXPECT_TRUE(load.loading());
    loaded.serialize(load);

    EXPECT_TRUE(load.at_end());
    EXPECT_EQ(loaded.u8, saved.u8);
    EXPECT_EQ(loaded.u16, saved.u16);
    EXPECT_EQ(loaded.u32, saved.u32);
    EXPECT_EQ(loaded.u64, saved.u64);
    EXPECT_EQ(loaded.i8, saved.i8);
    EXPECT_EQ(loaded.i16, saved.i16);
    EXPECT_EQ(loaded.i32, saved.i32);
    EXPECT_EQ(loaded.i64, saved.i64);
    EXPECT_EQ(loaded.colour, saved.colour);
    EXPECT_EQ(loaded.small, saved.small);
    EXPECT_TRUE(loaded.yes);
    EXPECT_FALSE(loaded.no);
    EXPECT_EQ(loaded.halves, saved.halves);
    EXPECT_TRUE(loaded.empty.empty());
    EXPECT_EQ(loaded.text, saved.text);
    EXPECT_EQ(loaded.blank, "");
}

TEST(StateArchive, FieldsAreFixedWidthAndBigEndian) {
    auto archive = StateArchive::for_save();
    std::uint32_t word = 0x0102'0304;
    std::uint16_t half = 0xABCD;
    std::int16_t negative = -2;
    std::uint64_t big = 0x1122'3344'5566'7788ULL;
    Colour colour = Colour::green;
    Small small = Small::b;
    bool flag = true;
    std::vector<std::uint16_t> halves{0x0A0B};
    std::string text = "AB";
    archive.io(word);
    archive.io(half);
    archive.io(negative);
    archive.io(big);
    archive.io(colour);
    archive.io(small);
    archive.io(flag);
    archive.io(halves);
    archive.io(text);
    archive.tag("CORE", 1);

    const std::vector<std::uint8_t> expected{
        0x01, 0x02, 0x03, 0x04,                                     // word
        0xAB, 0xCD,                                                 // half
        0xFF, 0xFE,                                                 // -2
        0x11, 0x22, 0x33, 0x44, 0x55, 0x66, 0x77, 0x88,             // doubleword
        0x02, 0x03,                                                 // enum, its underlying width
        0xFE,                                                       // one-byte enum
        0x01,                                                       // bool
        0x00, 0x00, 0x00, 0x01, 0x0A, 0x0B,                         // vector: count, then elements
        0x00, 0x00, 0x00, 0x02, 'A',  'B',                          // string: count, then bytes
        0x00, 0x00, 0x00, 0x04, 'C',  'O',  'R',  'E',  0x00, 0x01, // tag: name, version
    };
    EXPECT_EQ(archive.bytes(), expected);
}

TEST(StateArchive, TagOfAnotherPartIsRefusedWithTheByteOffset) {
    auto save = StateArchive::for_save();
    std::uint32_t word = 7;
    save.io(word);
    save.tag("CHAN", 1);

    auto load = StateArchive::for_load(save.bytes());
    load.io(word);
    try {
        load.tag("CORE", 1);
        ADD_FAILURE() << "a CHAN part was read as CORE";
    } catch (const StateError& error) {
        EXPECT_TRUE(contains(error.what(), "byte 4")) << error.what();
        EXPECT_TRUE(contains(error.what(), "'CORE'")) << error.what();
        EXPECT_TRUE(contains(error.what(), "'CHAN'")) << error.what();
    }
}

TEST(StateArchive, TagOfAnotherVersionIsRefused) {
    auto save = StateArchive::for_save();
    save.tag("CHAN", 2);

    auto load = StateArchive::for_load(save.bytes());
    try {
        load.tag("CHAN", 1);
        ADD_FAILURE() << "version 2 was read as version 1";
    } catch (const StateError& error) {
        EXPECT_TRUE(contains(error.what(), "byte 0")) << error.what();
        EXPECT_TRUE(contains(error.what(), "version 1")) << error.what();
        EXPECT_TRUE(contains(error.what(), "version 2")) << error.what();
    }
}

TEST(StateArchive, TruncatedSnapshotIsRefusedWithTheByteOffset) {
    auto save = StateArchive::for_save();
    std::uint32_t first = 1;
    std::uint32_t second = 2;
    save.io(first);
    save.io(second);
    std::vector<std::uint8_t> bytes = save.bytes();
    bytes.resize(6);

    auto load = StateArchive::for_load(bytes);
    load.io(first);
    EXPECT_EQ(first, 1u);
    try {
        load.io(second);
        ADD_FAILURE() << "a cut-off field was read";
    } catch (const StateError& error) {
        EXPECT_TRUE(contains(error.what(), "ends at byte 6")) << error.what();
        EXPECT_TRUE(contains(error.what(), "needed at byte 4")) << error.what();
        EXPECT_TRUE(contains(error.what(), "4 more bytes")) << error.what();
    }
}

TEST(StateArchive, VectorLongerThanTheSnapshotIsRefusedBeforeReading) {
    auto save = StateArchive::for_save();
    std::uint32_t count = 1'000'000; // a vector count with no elements after it
    save.io(count);

    auto load = StateArchive::for_load(save.bytes());
    std::vector<std::uint32_t> values;
    try {
        load.io(values);
        ADD_FAILURE() << "a vector beyond the end was read";
    } catch (const StateError& error) {
        EXPECT_TRUE(contains(error.what(), "needed at byte 4")) << error.what();
    }
    EXPECT_TRUE(values.empty());
}

TEST(StateArchive, EmptySnapshotHasNothingToRead) {
    auto load = StateArchive::for_load({});
    EXPECT_TRUE(load.at_end());
    std::uint8_t byte = 0;
    EXPECT_THROW(load.io(byte), StateError);
    EXPECT_THROW(load.tag("CORE", 1), StateError);
}

} // namespace
} // namespace emu
