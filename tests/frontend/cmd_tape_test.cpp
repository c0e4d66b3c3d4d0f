// `m44 tape init/ls/put/get`, called as the command line calls it (front::cli::tape_command with
// its arguments): the labelled layout it writes, the listing, extraction of F, FB, V and U data
// sets, and bad arguments and bad input refused with the tape left as it was.
#include "emulator/tape_labels/tape_labels.h"
#include "frontend/cmd_tape.h"
#include "tests/devices/tape_2400/tape_test_support.h"

#include <gtest/gtest.h>
#include <iostream>
#include <sstream>

namespace dev {
namespace {

using emu::is_dummy_hdr1;
using emu::parse_vol1;

using test::pattern;
using test::read_file;
using test::ScratchDir;
using test::write_file;

// Runs `m44 tape ARGS...`, capturing what it prints.
struct CommandRun {
    int code = 0;
    std::string out;
    std::string err;
};

CommandRun tape(std::vector<std::string> args) {
    std::ostringstream out;
    std::ostringstream err;
    auto* old_out = std::cout.rdbuf(out.rdbuf());
    auto* old_err = std::cerr.rdbuf(err.rdbuf());
    const int code = front::cli::tape_command(args);
    std::cout.rdbuf(old_out);
    std::cerr.rdbuf(old_err);
    return CommandRun{.code = code, .out = out.str(), .err = err.str()};
}

class TapeCommand : public ::testing::Test {
protected:
    std::string path(const std::string& name) const { return (dir / name).string(); }
    ScratchDir dir;
};

TEST_F(TapeCommand, InitWritesVol1AndADummyHdr1LikeHetinit) {
    const CommandRun run = tape({"init", path("t.aws"), "ANIMT1", "--owner", "HERCULES"});
    ASSERT_EQ(run.code, 0) << run.err;
    const auto bytes = read_file(path("t.aws"));
    EXPECT_EQ(bytes.size(), 178u); // the size hetinit -d gives (docs/tape-2400.md)
    AwsTape image = AwsTape::open(path("t.aws"), AwsTape::Access::read_only);
    std::vector<std::uint8_t> data;
    image.read_forward(data);
    EXPECT_EQ(parse_vol1(data).owner, "HERCULES");
    image.read_forward(data);
    EXPECT_TRUE(is_dummy_hdr1(data));
    EXPECT_TRUE(image.block(2).tape_mark);
}

TEST_F(TapeCommand, InitRefusesAnExistingFileAndABadSerial) {
    write_file(path("t.aws"), {1, 2, 3});
    EXPECT_EQ(tape({"init", path("t.aws"), "V1"}).code, 1);
    EXPECT_EQ(read_file(path("t.aws")), (std::vector<std::uint8_t>{1, 2, 3}));
    EXPECT_EQ(tape({"init", path("n.aws"), "TOOLONG1"}).code, 1);
    EXPECT_FALSE(std::filesystem::exists(path("n.aws")));
}

TEST_F(TapeCommand, PutListGetRoundTripsEveryRecordFormat) {
    ASSERT_EQ(tape({"init", path("t.aws"), "ANIMT1"}).code, 0);
    const auto fixed = pattern(2000, 1);
    write_file(path("fb.dat"), fixed);
    const auto undefined = pattern(70'000, 2);
    write_file(path("u.dat"), undefined);
    std::vector<std::uint8_t> variable;
    for (std::uint8_t r = 1; r <= 30; ++r) {
        const std::uint16_t length = static_cast<std::uint16_t>(4 + r * 3);
        variable.insert(variable.end(), {static_cast<std::uint8_t>(length >> 8),
                                         static_cast<std::uint8_t>(length & 0xFF), 0, 0});
        const auto body = pattern(length - 4u, r);
        variable.insert(variable.end(), body.begin(), body.end());
    }
    write_file(path("v.dat"), variable);

    CommandRun run = tape({"put", path("t.aws"), "ANIM.FRAMES", path("fb.dat"), "--recfm", "FB",
                           "--lrecl", "80", "--blksize", "800", "--created", "1972.045"});
    ASSERT_EQ(run.code, 0) << run.err;
    EXPECT_EQ(run.out, path("t.aws") + ": data set 1 ANIM.FRAMES written, 3 blocks, 2000 bytes\n");
    ASSERT_EQ(tape({"put", path("t.aws"), "ANIM.U", path("u.dat"), "--created", "1972.045"}).code,
              0);
    ASSERT_EQ(tape({"put", path("t.aws"), "ANIM.V", path("v.dat"), "--recfm", "VB", "--lrecl",
                    "100", "--blksize", "300", "--density", "800", "--created", "1972.046"})
                  .code,
              0);
    ASSERT_EQ(tape({"put", path("t.aws"), "ANIM.F", path("fb.dat"), "--recfm", "F", "--lrecl",
                    "500", "--created", "1972.046"})
                  .code,
              0);

    run = tape({"ls", path("t.aws")});
    ASSERT_EQ(run.code, 0) << run.err;
    const std::string expected =
        path("t.aws") +
        ": 46 blocks and tape marks, 77175 bytes of image\n"
        "VOL1 volume ANIMT1, owner ''\n"
        "file  data set name        recfm  lrecl  blksize  density  created   blocks       bytes\n"
        "   1  ANIM.FRAMES          FB        80      800     1600  1972.045       3        2000\n"
        "   2  ANIM.U               U          0    32760     1600  1972.045       3       70000\n"
        "   3  ANIM.V               VB       100      300      800  1972.046       6        1539\n"
        "   4  ANIM.F               F        500      500     1600  1972.046       4        2000\n";
    EXPECT_EQ(run.out, expected);

    EXPECT_EQ(tape({"get", path("t.aws"), "1", path("out1")}).code, 0);
    EXPECT_EQ(read_file(path("out1")), fixed);
    EXPECT_EQ(tape({"get", path("t.aws"), "2", path("out2")}).code, 0);
    EXPECT_EQ(read_file(path("out2")), undefined);
    EXPECT_EQ(tape({"get", path("t.aws"), "3", path("out3")}).code, 0);
    EXPECT_EQ(read_file(path("out3")), variable);
    EXPECT_EQ(tape({"get", path("t.aws"), "4", path("out4")}).code, 0);
    EXPECT_EQ(read_file(path("out4")), fixed);
}

TEST_F(TapeCommand, BadInputLeavesTheTapeAsItWas) {
    ASSERT_EQ(tape({"init", path("t.aws"), "V1"}).code, 0);
    const auto before = read_file(path("t.aws"));
    write_file(path("odd.dat"), pattern(81, 1));
    EXPECT_EQ(
        tape({"put", path("t.aws"), "A.B", path("odd.dat"), "--recfm", "F", "--lrecl", "80"}).code,
        1);
    EXPECT_EQ(tape({"put", path("t.aws"), "a.b", path("odd.dat")}).code, 1);
    EXPECT_EQ(tape({"put", path("t.aws"), "A.B", path("missing.dat")}).code, 1);
    EXPECT_EQ(tape({"put", path("t.aws"), "A.B", path("odd.dat"), "--recfm", "FB", "--lrecl", "80",
                    "--blksize", "100"})
                  .code,
              2);
    EXPECT_EQ(tape({"put", path("t.aws"), "A.B", path("odd.dat"), "--recfm", "V"}).code, 1);
    EXPECT_EQ(tape({"put", path("t.aws"), "A.B", path("odd.dat"), "--recfm", "Q"}).code, 2);
    EXPECT_EQ(tape({"put", path("t.aws"), "A.B", path("odd.dat"), "--bogus", "1"}).code, 2);
    EXPECT_EQ(tape({"put", path("t.aws"), "A.B", path("odd.dat"), "--created", "72"}).code, 2);
    EXPECT_EQ(read_file(path("t.aws")), before);
    EXPECT_EQ(tape({"get", path("t.aws"), "1", path("x")}).code, 1);
    EXPECT_EQ(tape({"get", path("t.aws"), "zero", path("x")}).code, 1);
    EXPECT_FALSE(std::filesystem::exists(path("x")));
    EXPECT_EQ(tape({"frobnicate"}).code, 2);
    EXPECT_EQ(tape({}).code, 2);
}

TEST_F(TapeCommand, CorruptImageIsReportedWithFileBlockAndOffset) {
    ASSERT_EQ(tape({"init", path("t.aws"), "V1"}).code, 0);
    auto bytes = read_file(path("t.aws"));
    bytes[88] = 0x07; // the dummy HDR1's previous-length field
    write_file(path("t.aws"), bytes);
    const CommandRun run = tape({"ls", path("t.aws")});
    EXPECT_EQ(run.code, 1);
    EXPECT_NE(run.err.find(path("t.aws") + "': block 2 at byte offset 86"), std::string::npos)
        << run.err;
    EXPECT_EQ(read_file(path("t.aws")), bytes);
}

TEST_F(TapeCommand, UnlabelledTapeIsListedButNotAppendedTo) {
    write_file(path("nl.aws"),
               AwsTape::encode(std::vector<AwsRecord>{test::block(pattern(100, 1)),
                                                      test::tape_mark(), test::tape_mark()}));
    const CommandRun run = tape({"ls", path("nl.aws")});
    EXPECT_EQ(run.code, 0);
    EXPECT_NE(run.out.find("unlabelled tape\nfile  blocks       bytes  min block  max block\n"
                           "   1       1         100        100        100\n"),
              std::string::npos)
        << run.out;
    write_file(path("d.dat"), pattern(10, 1));
    EXPECT_EQ(tape({"put", path("nl.aws"), "A.B", path("d.dat")}).code, 1);
    EXPECT_EQ(tape({"get", path("nl.aws"), "1", path("o")}).code, 0);
    EXPECT_EQ(read_file(path("o")), pattern(100, 1));
}

} // namespace
} // namespace dev

namespace dev {
namespace {

TEST(TapeCommandListing, AFileCutShortByAKillIsListedAsIncomplete) {
    ScratchDir dir;
    const std::string tape_path = (dir / "t.aws").string();
    ASSERT_EQ(tape({"init", tape_path, "ANIMT1"}).code, 0);
    write_file(dir / "a.dat", pattern(1600, 1));
    ASSERT_EQ(tape({"put", tape_path, "ANIM.ONE", (dir / "a.dat").string()}).code, 0);
    const auto whole = read_file(tape_path);
    write_file(dir / "b.dat", pattern(4000, 2));
    ASSERT_EQ(tape({"put", tape_path, "ANIM.TWO", (dir / "b.dat").string()}).code, 0);
    // The second put killed part way, at a block boundary (a kill never tears a block: the
    // data goes before its header): it began at the final tape mark of the first file's pair
    // and wrote HDR1, HDR2 (86 bytes each with their headers) and a tape mark; no data, no
    // trailer labels.
    const auto both = read_file(tape_path);
    const std::size_t cut = whole.size() - 6 + 86 + 86 + 6;
    write_file(tape_path, std::vector<std::uint8_t>(
                              both.begin(), both.begin() + static_cast<std::ptrdiff_t>(cut)));
    const CommandRun run = tape({"ls", tape_path});
    EXPECT_EQ(run.code, 0) << run.err;
    EXPECT_NE(run.out.find("ANIM.ONE"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("incomplete"), std::string::npos) << run.out;
}

} // namespace
} // namespace dev
