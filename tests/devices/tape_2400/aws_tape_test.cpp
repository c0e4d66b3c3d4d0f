// The AWSTAPE image (Hercules tapedev.h / awstape.c layout; docs/tape-2400.md, "AWS image"):
// byte-exact encoding, round trips through write and read, forward and backward
// reading, positioning, truncation on write, and every malformed image refused with a message
// naming the file, the block and the byte offset.
#include "emulator/core/error.h"
#include "tests/devices/tape_2400/tape_test_support.h"

#include <gtest/gtest.h>
#include <stdexcept>
#include <string>

namespace dev {
namespace {

using test::block;
using test::pattern;
using test::read_file;
using test::ScratchDir;
using test::tape_mark;
using test::write_file;

TEST(AwsTape, EncodeRefusesAnEmptyBlockThatIsNotATapeMark) {
    const std::vector<AwsRecord> records{block(pattern(80, 1)), block({}), tape_mark()};
    EXPECT_THROW(AwsTape::encode(records), std::logic_error);
    const std::vector<AwsRecord> marks{tape_mark(), tape_mark()};
    EXPECT_EQ(AwsTape::encode(marks).size(), 2 * AwsTape::header_bytes);
}

TEST(AwsTape, EncodesHeadersLittleEndianAsHerculesWritesThem) {
    const std::vector<AwsRecord> records{block(pattern(80, 1)), tape_mark(), block(pattern(3, 2))};
    const auto bytes = AwsTape::encode(records);
    ASSERT_EQ(bytes.size(), 6 + 80 + 6 + 6 + 3u);
    EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + 6),
              (std::vector<std::uint8_t>{0x50, 0x00, 0x00, 0x00, 0xA0, 0x00}));
    // The tape mark's previous-length field still holds the block before it.
    EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin() + 86, bytes.begin() + 92),
              (std::vector<std::uint8_t>{0x00, 0x00, 0x50, 0x00, 0x40, 0x00}));
    EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin() + 92, bytes.begin() + 98),
              (std::vector<std::uint8_t>{0x03, 0x00, 0x00, 0x00, 0xA0, 0x00}));
}

TEST(AwsTape, WrittenImageIsTheEncodingAndReadsBack) {
    ScratchDir dir;
    const auto path = dir / "t.aws";
    const std::vector<AwsRecord> records{
        block(pattern(800, 1)),    block(pattern(1, 9)), tape_mark(),
        block(pattern(65'535, 3)), tape_mark(),          tape_mark()};
    {
        AwsTape tape = AwsTape::create(path);
        for (const auto& r : records) {
            r.tape_mark ? tape.write_tape_mark() : tape.write_block(r.data);
        }
    }
    EXPECT_EQ(read_file(path), AwsTape::encode(records));
    AwsTape tape = AwsTape::open(path, AwsTape::Access::read_only);
    ASSERT_EQ(tape.block_count(), records.size());
    std::vector<std::uint8_t> data;
    for (const auto& r : records) {
        const auto found = tape.read_forward(data);
        EXPECT_EQ(found, r.tape_mark ? AwsTape::Found::tape_mark : AwsTape::Found::data);
        EXPECT_EQ(data, r.data);
    }
    EXPECT_EQ(tape.read_forward(data), AwsTape::Found::end_of_data);
    for (std::size_t i = records.size(); i-- > 0;) {
        const auto found = tape.read_backward(data);
        EXPECT_EQ(found, records[i].tape_mark ? AwsTape::Found::tape_mark : AwsTape::Found::data);
        EXPECT_EQ(data, records[i].data);
    }
    EXPECT_EQ(tape.read_backward(data), AwsTape::Found::load_point);
    EXPECT_TRUE(tape.at_load_point());
}

TEST(AwsTape, ReadsABlockSplitIntoChunks) {
    // Hercules' strict AWSTAPE mode splits blocks into chunks: X'80', X'00', X'20'.
    ScratchDir dir;
    const auto data = pattern(10, 5);
    std::vector<std::uint8_t> bytes{4, 0, 0, 0, 0x80, 0};
    bytes.insert(bytes.end(), data.begin(), data.begin() + 4);
    bytes.insert(bytes.end(), {4, 0, 4, 0, 0x00, 0});
    bytes.insert(bytes.end(), data.begin() + 4, data.begin() + 8);
    bytes.insert(bytes.end(), {2, 0, 4, 0, 0x20, 0});
    bytes.insert(bytes.end(), data.begin() + 8, data.end());
    bytes.insert(bytes.end(), {0, 0, 2, 0, 0x40, 0});
    write_file(dir / "c.aws", bytes);
    AwsTape tape = AwsTape::open(dir / "c.aws", AwsTape::Access::read_only);
    ASSERT_EQ(tape.block_count(), 2u);
    EXPECT_EQ(tape.block(0).length, 10u);
    std::vector<std::uint8_t> got;
    EXPECT_EQ(tape.read_forward(got), AwsTape::Found::data);
    EXPECT_EQ(got, data);
    EXPECT_EQ(tape.read_forward(got), AwsTape::Found::tape_mark);
    EXPECT_EQ(tape.read_backward(got), AwsTape::Found::tape_mark);
    EXPECT_EQ(tape.read_backward(got), AwsTape::Found::data);
    EXPECT_EQ(got, data);
}

TEST(AwsTape, WritingInTheMiddleTruncatesWhatFollowsAsATapeDoes) {
    ScratchDir dir;
    const auto path = dir / "t.aws";
    write_file(
        path, AwsTape::encode(std::vector<AwsRecord>{block(pattern(100, 1)), block(pattern(200, 2)),
                                                     tape_mark(), block(pattern(300, 3))}));
    {
        AwsTape tape = AwsTape::open(path, AwsTape::Access::read_write);
        tape.seek(1);
        tape.write_block(pattern(50, 7));
        EXPECT_EQ(tape.block_count(), 2u);
        EXPECT_EQ(tape.position(), 2u);
        EXPECT_TRUE(tape.at_end_of_data());
    }
    EXPECT_EQ(read_file(path), AwsTape::encode(std::vector<AwsRecord>{block(pattern(100, 1)),
                                                                      block(pattern(50, 7))}));
    {
        AwsTape tape = AwsTape::open(path, AwsTape::Access::read_write);
        tape.seek(1);
        tape.erase_from_position();
        EXPECT_EQ(tape.block_count(), 1u);
    }
    EXPECT_EQ(read_file(path), AwsTape::encode(std::vector<AwsRecord>{block(pattern(100, 1))}));
}

TEST(AwsTape, PositioningAndSpacing) {
    ScratchDir dir;
    write_file(dir / "t.aws", AwsTape::encode(std::vector<AwsRecord>{
                                  block(pattern(10, 1)), tape_mark(), block(pattern(20, 2))}));
    AwsTape tape = AwsTape::open(dir / "t.aws", AwsTape::Access::read_only);
    std::uint32_t length = 0;
    EXPECT_EQ(tape.space_forward(length), AwsTape::Found::data);
    EXPECT_EQ(length, 10u);
    EXPECT_EQ(tape.space_forward(length), AwsTape::Found::tape_mark);
    EXPECT_EQ(tape.space_forward(length), AwsTape::Found::data);
    EXPECT_EQ(length, 20u);
    EXPECT_EQ(tape.space_forward(length), AwsTape::Found::end_of_data);
    EXPECT_EQ(tape.space_backward(length), AwsTape::Found::data);
    tape.seek(0);
    EXPECT_EQ(tape.space_backward(length), AwsTape::Found::load_point);
    EXPECT_THROW(tape.seek(4), std::out_of_range);
    EXPECT_THROW(tape.write_block(pattern(1, 1)), std::logic_error); // read-only (no ring)
    EXPECT_EQ(tape.block_count(), 3u);
}

TEST(AwsTape, EmptyFileIsABlankReel) {
    ScratchDir dir;
    write_file(dir / "e.aws", {});
    AwsTape tape = AwsTape::open(dir / "e.aws", AwsTape::Access::read_only);
    EXPECT_EQ(tape.block_count(), 0u);
    EXPECT_TRUE(tape.at_end_of_data());
}

TEST(AwsTape, CreateRefusesAnExistingFile) {
    ScratchDir dir;
    write_file(dir / "x.aws", {1, 2, 3});
    EXPECT_THROW(AwsTape::create(dir / "x.aws"), emu::ConfigError);
    EXPECT_EQ(read_file(dir / "x.aws"), (std::vector<std::uint8_t>{1, 2, 3}));
}

// A malformed image: open() refuses it with a message naming the file, block and byte offset,
// and the file is left exactly as it was.
class BadImage : public ::testing::Test {
protected:
    void expect_refused(const std::vector<std::uint8_t>& bytes, const std::string& expected) {
        const auto path = dir / "bad.aws";
        write_file(path, bytes);
        for (const auto access : {AwsTape::Access::read_only, AwsTape::Access::read_write}) {
            try {
                AwsTape::open(path, access);
                ADD_FAILURE() << "accepted an image that should say: " << expected;
            } catch (const emu::InputError& error) {
                const std::string message = error.what();
                EXPECT_NE(message.find(path.string()), std::string::npos) << message;
                EXPECT_NE(message.find(expected), std::string::npos) << message;
            }
        }
        EXPECT_EQ(read_file(path), bytes);
    }
    std::vector<std::uint8_t> good() const {
        return AwsTape::encode(
            std::vector<AwsRecord>{block(pattern(80, 1)), tape_mark(), block(pattern(16, 2))});
    }
    ScratchDir dir;
};

TEST_F(BadImage, PreviousLengthDisagrees) {
    auto bytes = good();
    bytes[86 + 2] = 0x51; // the tape mark says the chunk before held 81 bytes
    expect_refused(bytes, "block 2 at byte offset 86: the previous-length field says 81 but the "
                          "chunk before holds 80 bytes");
}

TEST_F(BadImage, FirstBlockWithAPreviousLength) {
    auto bytes = good();
    bytes[2] = 0x01;
    expect_refused(bytes, "block 1 at byte offset 0: the previous-length field says 1");
}

TEST_F(BadImage, TruncatedBlock) {
    auto bytes = good();
    bytes.erase(bytes.end() - 5,
                bytes.end()); // (erase: resize trips a GCC 12 false warning under ASan)
    expect_refused(bytes, "block 3 at byte offset 92: truncated block: the chunk at byte offset "
                          "92 claims 16 bytes, 11 are on file");
}

TEST_F(BadImage, TruncatedHeader) {
    auto bytes = good();
    bytes.insert(bytes.end(), {0x10, 0x00, 0x10});
    expect_refused(bytes, "block 4 at byte offset 114: truncated chunk header (3 of 6 bytes");
}

TEST_F(BadImage, WrongFlags) {
    auto bytes = good();
    bytes[4] = 0xA4;
    expect_refused(bytes, "block 1 at byte offset 0: wrong chunk header (flags X'A4' X'00')");
    bytes = good();
    bytes[5] = 0x01;
    expect_refused(bytes, "wrong chunk header (flags X'A0' X'01')");
}

TEST_F(BadImage, HeaderOfZerosLeftByAnInterruptedWrite) {
    auto bytes = good();
    bytes.insert(bytes.end(), {0, 0, 0, 0, 0, 0, 1, 2, 3});
    expect_refused(bytes, "block 4 at byte offset 114: the previous-length field says 0 but the "
                          "chunk before holds 16");
    bytes = AwsTape::encode(std::vector<AwsRecord>{tape_mark()});
    bytes.insert(bytes.end(), {0, 0, 0, 0, 0, 0, 1, 2, 3});
    expect_refused(bytes, "block 2 at byte offset 6: wrong chunk header (length 0, flags X'00'");
}

TEST_F(BadImage, CompressedHetChunk) {
    auto bytes = good();
    bytes[4] = 0xA1;
    expect_refused(bytes, "compressed HET chunk, not AWS (hetupd -d converts it)");
}

TEST_F(BadImage, TapeMarkWithALength) {
    auto bytes = good();
    bytes[86] = 0x01;
    expect_refused(bytes, "block 2 at byte offset 86: wrong tape mark header (length 1");
}

TEST_F(BadImage, BlockWithoutItsEndOfRecordChunk) {
    std::vector<std::uint8_t> bytes{2, 0, 0, 0, 0x80, 0, 7, 7};
    expect_refused(bytes, "block 1 at byte offset 0: truncated block: the file ends before its "
                          "end-of-record chunk");
}

TEST_F(BadImage, MiddleChunkWithoutAStart) {
    std::vector<std::uint8_t> bytes{2, 0, 0, 0, 0x20, 0, 7, 7};
    expect_refused(bytes, "no start of record");
    bytes = {2, 0, 0, 0, 0x80, 0, 7, 7, 2, 0, 2, 0, 0xA0, 0, 8, 8};
    expect_refused(bytes, "a new record starts inside a block");
}

TEST_F(BadImage, MissingAndDirectory) {
    EXPECT_THROW(AwsTape::open(dir / "none.aws", AwsTape::Access::read_only), emu::InputError);
    EXPECT_THROW(AwsTape::open(dir.path(), AwsTape::Access::read_only), emu::InputError);
}

} // namespace
} // namespace dev

namespace dev {
namespace {

// Issue 16: a tape image is locked as a pack is (devices/common/image_lock.h): one writer (a
// reel with its ring in), or readers.
TEST(AwsTapeLock, ASecondWriterOrAReaderDuringAWriteIsRefused) {
    test::ScratchDir dir;
    const auto path = dir / "locked.aws";
    AwsTape writer = AwsTape::create(path);
    writer.write_tape_mark();
    EXPECT_THROW((void)AwsTape::open(path, AwsTape::Access::read_write), emu::InputError);
    EXPECT_THROW((void)AwsTape::open(path, AwsTape::Access::read_only), emu::InputError);
    { const AwsTape closed = std::move(writer); }
    AwsTape first = AwsTape::open(path, AwsTape::Access::read_only);
    AwsTape second = AwsTape::open(path, AwsTape::Access::read_only);
    try {
        (void)AwsTape::open(path, AwsTape::Access::read_write);
        FAIL() << "a writer was let in among readers";
    } catch (const emu::InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(
                      "AWS tape image '" + path.string() + "': in use: it is open elsewhere", 0),
                  0U)
            << e.what();
    }
}

} // namespace
} // namespace dev
