// Hercules 3.13's tape tools (Debian package hercules) as independent readers and writers of our
// AWSTAPE images (docs/tape-2400.md, "What Hercules' tools check"): tapemap and hetmap
// list a tape `m44 tape` wrote (their output text is compared, not their exit codes, which are
// unreliable), hetget extracts the same bytes, hetupd converts it to HET and back unchanged, and
// we read tapes made by hetinit and hetupd. The tools must be on PATH: a missing one fails.
#include "emulator/core/error.h"
#include "emulator/tape_labels/tape_labels.h"
#include "frontend/cmd_tape.h"
#include "tests/devices/tape_2400/tape_test_support.h"
#include "tests/support/host_tools.h"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <gtest/gtest.h>
#include <iostream>
#include <sstream>

namespace dev {
namespace {

using emu::parse_vol1;
using emu::read_directory;
using emu::TapeDirectory;

using test::pattern;
using test::read_file;
using test::ScratchDir;
using test::write_file;

bool on_path(const std::string& tool) {
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path ? path : "");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        std::error_code error;
        if (!dir.empty() &&
            std::filesystem::is_regular_file(std::filesystem::path(dir) / tool, error)) {
            return true;
        }
    }
    return false;
}

// Runs a Hercules tool; returns its standard output (the banners go to standard error).
std::string run_tool(const std::string& tool, const std::string& arguments) {
    if (!on_path(tool)) {
        ADD_FAILURE() << "Hercules tool '" << tool
                      << "' is not on PATH: install the hercules package (apt-get install "
                         "hercules)";
        return {};
    }
    return emu::test::capture(tool + " " + arguments + " 2>/dev/null");
}

std::string quoted(const std::filesystem::path& path) {
    return "'" + path.string() + "'";
}

int m44_tape(std::vector<std::string> args) {
    std::ostringstream sink;
    auto* old = std::cout.rdbuf(sink.rdbuf());
    const int code = front::cli::tape_command(args);
    std::cout.rdbuf(old);
    return code;
}

class TapeHerculesInterop : public ::testing::Test {
protected:
    // A volume ANIMT1 with two data sets: 2000 bytes FB 80/800 and 5000 bytes U 2048.
    void make_tape() {
        ASSERT_EQ(m44_tape({"init", tape.string(), "ANIMT1", "--owner", "HERCULES"}), 0);
        write_file(dir / "frames.dat", frames);
        write_file(dir / "blob.dat", blob);
        ASSERT_EQ(
            m44_tape({"put", tape.string(), "ANIM.FRAMES", (dir / "frames.dat").string(), "--recfm",
                      "FB", "--lrecl", "80", "--blksize", "800", "--created", "1972.045"}),
            0);
        ASSERT_EQ(m44_tape({"put", tape.string(), "ANIM.BLOB", (dir / "blob.dat").string(),
                            "--blksize", "2048", "--created", "1972.045"}),
                  0);
    }
    ScratchDir dir;
    std::filesystem::path tape = dir / "anim.aws";
    std::vector<std::uint8_t> frames = pattern(2000, 1);
    std::vector<std::uint8_t> blob = pattern(5000, 2);
};

TEST_F(TapeHerculesInterop, TapemapListsOurTape) {
    make_tape();
    // One "File" a tape-mark-delimited section: the labels are files of their own to tapemap,
    // and the final tape mark of the pair shows as an empty file (as tapemap shows it).
    const std::string expected =
        "VOL1ANIMT1                               HERCULES                               \n"
        "HDR1ANIM.FRAMES      ANIMT100010001000100 720450000000000000IBM OS/360          \n"
        "HDR2F008000008030M44TAPE /PUT         B                                         \n"
        "File 1: Blocks=3, block size min=80, max=80\n"
        "File 2: Blocks=3, block size min=400, max=800\n"
        "EOF1ANIM.FRAMES      ANIMT100010001000100 720450000000000003IBM OS/360          \n"
        "EOF2F008000008030M44TAPE /PUT         B                                         \n"
        "File 3: Blocks=2, block size min=80, max=80\n"
        "HDR1ANIM.BLOB        ANIMT100010002000100 720450000000000000IBM OS/360          \n"
        "HDR2U020480000030M44TAPE /PUT                                                   \n"
        "File 4: Blocks=2, block size min=80, max=80\n"
        "File 5: Blocks=3, block size min=904, max=2048\n"
        "EOF1ANIM.BLOB        ANIMT100010002000100 720450000000000003IBM OS/360          \n"
        "EOF2U020480000030M44TAPE /PUT                                                   \n"
        "File 6: Blocks=2, block size min=80, max=80\n"
        "File 7: Blocks=0, block size min=0, max=0\n"
        "End of tape.\n";
    EXPECT_EQ(run_tool("tapemap", quoted(tape)), expected);
}

TEST_F(TapeHerculesInterop, HetmapDecodesOurLabels) {
    make_tape();
    const std::string out = run_tool("hetmap", quoted(tape));
    for (const std::string line :
         {"Label               : 'VOL1'\nVolume Serial       : 'ANIMT1'\n",
          "Owner Code          : 'HERCULES  '\n",
          "Label               : 'HDR1'\nDataset ID          : 'ANIM.FRAMES      '\n"
          "Volume Serial       : 'ANIMT1'\nVolume Sequence     : '0001'\n"
          "Dataset Sequence    : '0001'\n",
          "Creation Date       : ' 72045'\n",
          "Label               : 'HDR2'\nRecord Format       : 'F'\nBlock Size          : "
          "'00800'\nRecord Length       : '00080'\nDensity             : '3'\n",
          "Label               : 'EOF1'\nDataset ID          : 'ANIM.BLOB        '\n",
          "Block Count Low     : '000003'\n",
          "Summary             :\nFiles               : 7\nBlocks              : 15\n"
          "Uncompressed bytes  : 7720\n"}) {
        EXPECT_NE(out.find(line), std::string::npos) << "missing:\n" << line << "\nin:\n" << out;
    }
}

TEST_F(TapeHerculesInterop, HetgetExtractsIdenticalFiles) {
    make_tape();
    const auto frames_out = dir / "frames.out";
    const auto blob_out = dir / "blob.out";
    const std::string first = run_tool("hetget", quoted(tape) + " " + quoted(frames_out) + " 1");
    // hetget takes its DCB from HDR2 (it shows FB as F: it ignores the block attribute).
    EXPECT_NE(first.find("DSN=ANIM.FRAMES"), std::string::npos) << first;
    EXPECT_NE(first.find("RECFM=F     LRECL=00080  BLKSIZE=800"), std::string::npos) << first;
    EXPECT_EQ(read_file(frames_out), frames);
    run_tool("hetget", quoted(tape) + " " + quoted(blob_out) + " 2");
    EXPECT_EQ(read_file(blob_out), blob);
}

TEST_F(TapeHerculesInterop, HetupdConvertsOurTapeToHetAndBackUnchanged) {
    make_tape();
    run_tool("hetupd", "-z " + quoted(tape) + " " + quoted(dir / "anim.het"));
    // HET chunks are compressed: we refuse them by name rather than misread them.
    try {
        AwsTape::open(dir / "anim.het", AwsTape::Access::read_only);
        ADD_FAILURE() << "a compressed HET image was accepted";
    } catch (const emu::InputError& error) {
        EXPECT_NE(std::string(error.what()).find("compressed HET chunk"), std::string::npos)
            << error.what();
    }
    run_tool("hetupd", "-d " + quoted(dir / "anim.het") + " " + quoted(dir / "back.aws"));
    EXPECT_EQ(read_file(dir / "back.aws"), read_file(tape));
}

TEST_F(TapeHerculesInterop, WeReadATapeMadeByHetinitAndHetupd) {
    const auto het = dir / "h.het";
    const auto aws = dir / "h.aws";
    run_tool("hetinit", quoted(het) + " TAPE02 OWNER2");
    run_tool("hetupd", "-d " + quoted(het) + " " + quoted(aws));
    ASSERT_TRUE(std::filesystem::exists(aws));
    {
        AwsTape image = AwsTape::open(aws, AwsTape::Access::read_only);
        const TapeDirectory directory = read_directory(image);
        ASSERT_TRUE(directory.labelled());
        EXPECT_EQ(directory.vol1->volser, "TAPE02");
        EXPECT_EQ(directory.vol1->owner, "OWNER2");
        EXPECT_TRUE(directory.files.empty());
        EXPECT_EQ(directory.append_position, 1u); // over hetinit's dummy HDR1
    }
    // Our data set on Hercules' volume, read back by Hercules.
    write_file(dir / "f.dat", frames);
    ASSERT_EQ(m44_tape({"put", aws.string(), "ANIM.FRAMES", (dir / "f.dat").string(), "--recfm",
                        "F", "--lrecl", "400", "--created", "1972.045"}),
              0);
    run_tool("hetget", quoted(aws) + " " + quoted(dir / "f.out") + " 1");
    EXPECT_EQ(read_file(dir / "f.out"), frames);
    const std::string map = run_tool("tapemap", quoted(aws));
    EXPECT_NE(map.find("File 2: Blocks=5, block size min=400, max=400\n"), std::string::npos)
        << map;
}

TEST_F(TapeHerculesInterop, WeReadAnAwsTapeMadeByHetinitDirectly) {
    const auto aws = dir / "d.aws";
    run_tool("hetinit", "-d " + quoted(aws) + " TAPE01 HERCULES");
    EXPECT_EQ(std::filesystem::file_size(aws), 178u);
    Tape2400 drive;
    drive.mount(aws, false);
    EXPECT_EQ(drive.tape()->block_count(), 3u);
    AwsTape image = AwsTape::open(aws, AwsTape::Access::read_only);
    std::vector<std::uint8_t> data;
    image.read_forward(data);
    EXPECT_EQ(parse_vol1(data).volser, "TAPE01");
}

} // namespace
} // namespace dev
