// Tests for EBCDIC code page 037 conversion (Unicode mapping CP037.TXT) and the strict UTF-8
// front end used for host card decks and console scripts.
#include "emulator/text/ebcdic.h"

#include <cstdint>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace emu {
namespace {

// UTF-8 spelled as escapes so the test does not depend on the source character set.
constexpr const char* cent_sign = "\xC2\xA2";
constexpr const char* not_sign = "\xC2\xAC";
constexpr const char* euro_sign = "\xE2\x82\xAC";

static_assert(ascii_to_ebcdic('A') == 0xC1, "tables are usable in constant expressions");

std::vector<std::uint8_t> ebcdic_of(std::string_view utf8) {
    const EbcdicConversion conversion = to_ebcdic_strict(utf8);
    EXPECT_TRUE(conversion.ok()) << describe_ebcdic_error(conversion);
    return conversion.bytes;
}

TEST(Ebcdic, LettersAndDigits) {
    EXPECT_EQ(ascii_to_ebcdic('A'), 0xC1);
    EXPECT_EQ(ascii_to_ebcdic('I'), 0xC9);
    EXPECT_EQ(ascii_to_ebcdic('J'), 0xD1);
    EXPECT_EQ(ascii_to_ebcdic('S'), 0xE2);
    EXPECT_EQ(ascii_to_ebcdic('Z'), 0xE9);
    EXPECT_EQ(ascii_to_ebcdic('a'), 0x81);
    EXPECT_EQ(ascii_to_ebcdic('z'), 0xA9);
    EXPECT_EQ(ascii_to_ebcdic('0'), 0xF0);
    EXPECT_EQ(ascii_to_ebcdic('9'), 0xF9);
}

TEST(Ebcdic, Punctuation) {
    EXPECT_EQ(ascii_to_ebcdic(' '), 0x40);
    EXPECT_EQ(ascii_to_ebcdic('.'), 0x4B);
    EXPECT_EQ(ascii_to_ebcdic('$'), 0x5B);
    EXPECT_EQ(ascii_to_ebcdic('|'), 0x4F);
    EXPECT_EQ(ascii_to_ebcdic('!'), 0x5A);
    EXPECT_EQ(ascii_to_ebcdic('['), 0xBA);
    EXPECT_EQ(ascii_to_ebcdic(']'), 0xBB);
    EXPECT_EQ(ascii_to_ebcdic('('), 0x4D);
    EXPECT_EQ(ascii_to_ebcdic('*'), 0x5C);
    EXPECT_EQ(ascii_to_ebcdic(','), 0x6B);
    EXPECT_EQ(ascii_to_ebcdic('\''), 0x7D);
    EXPECT_EQ(ascii_to_ebcdic('='), 0x7E);
}

TEST(Ebcdic, CentAndNotSigns) {
    EXPECT_EQ(ebcdic_from_latin1(0xA2), 0x4A);
    EXPECT_EQ(ebcdic_from_latin1(0xAC), 0x5F);
    EXPECT_EQ(ebcdic_of(cent_sign), (std::vector<std::uint8_t>{0x4A}));
    EXPECT_EQ(ebcdic_of(not_sign), (std::vector<std::uint8_t>{0x5F}));
    EXPECT_EQ(from_ebcdic_to_utf8(std::vector<std::uint8_t>{0x4A, 0x5F}),
              std::string(cent_sign) + not_sign);
}

TEST(Ebcdic, ControlCodes) {
    EXPECT_EQ(ascii_to_ebcdic('\0'), 0x00);
    EXPECT_EQ(ascii_to_ebcdic('\t'), 0x05);
    EXPECT_EQ(ascii_to_ebcdic('\n'), 0x25);
    EXPECT_EQ(ascii_to_ebcdic('\r'), 0x0D);
    EXPECT_EQ(latin1_from_ebcdic(0x15), 0x85); // NL <-> NEL
}

TEST(Ebcdic, AllBytesRoundTrip) {
    for (unsigned i = 0; i < 256; ++i) {
        const auto byte = static_cast<std::uint8_t>(i);
        EXPECT_EQ(latin1_from_ebcdic(ebcdic_from_latin1(byte)), byte) << i;
        EXPECT_EQ(ebcdic_from_latin1(latin1_from_ebcdic(byte)), byte) << i;
    }
}

TEST(Ebcdic, AllBytesRoundTripThroughUtf8) {
    std::vector<std::uint8_t> all;
    for (unsigned i = 0; i < 256; ++i) {
        all.push_back(static_cast<std::uint8_t>(i));
    }
    const std::string utf8 = from_ebcdic_to_utf8(all);
    EXPECT_EQ(utf8.size(), 128U + 2U * 128U); // ASCII one byte, the rest two
    EXPECT_EQ(ebcdic_of(utf8), all);
    EXPECT_EQ(latin1_to_ebcdic(ebcdic_to_latin1(all)), all);
}

TEST(Ebcdic, StringHelpers) {
    const std::vector<std::uint8_t> expected{0xC8, 0xC9, 0x40, 0xF4, 0xF4, 0x4B};
    EXPECT_EQ(latin1_to_ebcdic("HI 44."), expected);
    EXPECT_EQ(ebcdic_to_latin1(expected), "HI 44.");
    EXPECT_EQ(ebcdic_of("HI 44."), expected);
    EXPECT_EQ(from_ebcdic_to_utf8(expected), "HI 44.");
    EXPECT_TRUE(to_ebcdic_strict("").ok());
    EXPECT_TRUE(to_ebcdic_strict("").bytes.empty());
}

TEST(Ebcdic, EuroSignIsReportedWithOffset) {
    const std::string text = std::string("AB") + euro_sign + "C";
    const EbcdicConversion conversion = to_ebcdic_strict(text);
    EXPECT_FALSE(conversion.ok());
    EXPECT_EQ(conversion.error, EbcdicError::unmappable_character);
    ASSERT_TRUE(conversion.bad_offset.has_value());
    EXPECT_EQ(*conversion.bad_offset, 2U);
    EXPECT_EQ(conversion.bad_index, 2U);
    EXPECT_EQ(conversion.bad_char, euro_sign);
    EXPECT_EQ(conversion.bad_code_point, U'\u20AC');
    EXPECT_EQ(conversion.bytes, (std::vector<std::uint8_t>{0xC1, 0xC2}));
    EXPECT_EQ(describe_ebcdic_error(conversion),
              std::string("character '") + euro_sign + "' (U+20AC) has no EBCDIC code");
}

TEST(Ebcdic, OffsetCountsBytesAndIndexCountsCharacters) {
    const std::string text = std::string(cent_sign) + cent_sign + euro_sign;
    const EbcdicConversion conversion = to_ebcdic_strict(text);
    ASSERT_TRUE(conversion.bad_offset.has_value());
    EXPECT_EQ(*conversion.bad_offset, 4U);
    EXPECT_EQ(conversion.bad_index, 2U);
}

TEST(Ebcdic, FourByteCharacterIsUnmappable) {
    const EbcdicConversion conversion = to_ebcdic_strict("x\xF0\x9F\x98\x80");
    EXPECT_EQ(conversion.error, EbcdicError::unmappable_character);
    EXPECT_EQ(conversion.bad_offset, 1U);
    EXPECT_EQ(conversion.bad_code_point, U'\U0001F600');
    EXPECT_EQ(describe_ebcdic_error(conversion).find("(U+1F600)") != std::string::npos, true);
}

TEST(Ebcdic, MalformedUtf8IsReportedWithOffset) {
    const EbcdicConversion conversion = to_ebcdic_strict("A\xC3(");
    EXPECT_EQ(conversion.error, EbcdicError::malformed_utf8);
    EXPECT_EQ(conversion.bad_offset, 1U);
    EXPECT_EQ(conversion.bad_index, 1U);
    EXPECT_EQ(conversion.bad_char, "\xC3");
    EXPECT_EQ(conversion.bad_code_point, 0U);
    EXPECT_EQ(conversion.bytes, (std::vector<std::uint8_t>{0xC1}));
    EXPECT_EQ(describe_ebcdic_error(conversion), "malformed UTF-8 (byte X'C3')");
}

TEST(Ebcdic, TruncatedSequenceAtEnd) {
    const EbcdicConversion conversion = to_ebcdic_strict("AB\xE2\x82");
    EXPECT_EQ(conversion.error, EbcdicError::malformed_utf8);
    EXPECT_EQ(conversion.bad_offset, 2U);
    EXPECT_EQ(conversion.bad_char, "\xE2\x82");
    EXPECT_EQ(describe_ebcdic_error(conversion), "malformed UTF-8 (bytes X'E2 82')");
}

TEST(Ebcdic, IllFormedSequencesAreRejected) {
    for (const char* bad :
         {"\x80", "\xBF", "\xC0\xAF", "\xC1\xBF", "\xE0\x80\xAF", "\xED\xA0\x80",
          "\xF0\x80\x80\xAF", "\xF4\x90\x80\x80", "\xF5\x80\x80\x80", "\xFF", "\xE2\x28\xA1"}) {
        const EbcdicConversion conversion = to_ebcdic_strict(std::string("ok") + bad);
        EXPECT_EQ(conversion.error, EbcdicError::malformed_utf8) << bad;
        EXPECT_EQ(conversion.bad_offset, 2U) << bad;
    }
}

TEST(Ebcdic, DescribeIsEmptyWhenOk) {
    EXPECT_EQ(describe_ebcdic_error(to_ebcdic_strict("A")), "");
}

} // namespace
} // namespace emu
