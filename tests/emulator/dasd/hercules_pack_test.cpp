// Hercules 3.13's tools as independent readers and writers (docs/volumes-2314.md, "Hercules as an
// independent reader"): dasdls lists a pack made here; dasdseq, dasdcat and dasdpdsu give back
// byte-identical data; a pack made by dasdload lists and reads here, and the checker accepts it
// with exactly dasdload's known quirks as notes. The tools must be on PATH; a missing tool fails.
#include "emulator/dasd/pack_checker.h"
#include "emulator/text/ebcdic.h"
#include "frontend/cmd_pack.h"
#include "pack_test_support.h"

namespace emu::dasd {
namespace {

using test::quoted;
using test::read_file;
using test::run_tool;
using test::ScratchDir;
using test::write_file;

std::string joined(const std::vector<Bytes>& blocks) {
    std::string out;
    for (const Bytes& block : blocks) {
        out.append(block.begin(), block.end());
    }
    return out;
}

Bytes ebcdic_card(const std::string& text) {
    Bytes card = emu::latin1_to_ebcdic(text);
    card.resize(80, 0x40);
    return card;
}

TEST(Hercules, ReadsAPackMadeHere) {
    ScratchDir dir;
    const auto p = dir / "ours.2314";
    dev::CkdImage image = test::new_volume(p, "ANIM01");
    ImageVolumeStore store(image);
    Volume volume(store);
    std::vector<Bytes> cards;
    for (int i = 0; i < 100; ++i) {
        cards.push_back(ebcdic_card("FRAME " + std::to_string(i) + "  MOVE 10,20"));
    }
    std::vector<Bytes> text_blocks;
    for (std::size_t i = 0; i < cards.size(); i += 44) {
        Bytes block;
        for (std::size_t j = i; j < std::min(cards.size(), i + 44); ++j) {
            block.insert(block.end(), cards[j].begin(), cards[j].end());
        }
        text_blocks.push_back(block);
    }
    volume.put_sequential("ANIM.TEXT",
                          DatasetAttributes{dsorg_ps, recfm_f | recfm_blocked, 80, 3520}, {},
                          text_blocks);
    std::vector<Bytes> bin;
    for (int i = 0; i < 9; ++i) {
        bin.push_back(test::pattern(512, static_cast<std::uint8_t>(i)));
    }
    volume.put_sequential("ANIM.BIN", DatasetAttributes{dsorg_ps, recfm_f, 512, 512}, {}, bin);
    volume.allocate("ANIM.LIB", DatasetAttributes{dsorg_po, recfm_f | recfm_blocked, 80, 3120},
                    SpaceRequest{SpaceUnit::tracks, 10, 5, 5});
    const std::vector<Bytes> hello = {test::pattern(3120, 1), test::pattern(880, 2)};
    volume.put_member("ANIM.LIB", "HELLO", hello);
    volume.put_member("ANIM.LIB", "ABC", {test::pattern(800, 3)});
    ASSERT_TRUE(check_pack(image).accepted());

    const std::string ls = run_tool("dasdls", "-hdr -dsnl=20 " + quoted(p));
    EXPECT_NE(ls.find("VOLSER=ANIM01"), std::string::npos) << ls;
    EXPECT_NE(ls.find("ANIM.TEXT"), std::string::npos) << ls;
    EXPECT_NE(ls.find("PS  FB       80  3520"), std::string::npos) << ls;
    EXPECT_NE(ls.find("PS  F       512   512"), std::string::npos) << ls;
    EXPECT_NE(ls.find("PO  FB       80  3120"), std::string::npos) << ls;

    run_tool("dasdseq", quoted(p) + " ANIM.BIN", dir.path());
    EXPECT_TRUE(read_file(dir / "ANIM.BIN") == joined(bin));
    run_tool("dasdseq", "-ascii " + quoted(p) + " ANIM.TEXT", dir.path());
    const std::string text = read_file(dir / "ANIM.TEXT");
    EXPECT_NE(text.find("FRAME 0  MOVE 10,20"), std::string::npos) << text.substr(0, 200);
    EXPECT_NE(text.find("FRAME 99  MOVE 10,20"), std::string::npos);

    EXPECT_TRUE(run_tool("dasdcat", "-i " + quoted(p) + " 'ANIM.LIB/HELLO'") == joined(hello));
    // dasdcat lists the members in lower case (docs/volumes-2314.md).
    EXPECT_EQ(run_tool("dasdcat", "-i " + quoted(p) + " 'ANIM.LIB/?'"), "abc\nhello\n");
    run_tool("dasdpdsu", quoted(p) + " ANIM.LIB", dir.path());
    EXPECT_TRUE(read_file(dir / "hello.mac") == joined(hello));
    EXPECT_TRUE(read_file(dir / "abc.mac") == joined({test::pattern(800, 3)}));
}

TEST(Hercules, APackFromDasdloadReadsHere) {
    ScratchDir dir;
    write_file(dir / "hello.txt", "hello world\nsecond line\n");
    std::string bin;
    for (int i = 0; i < 2048; ++i) {
        bin.push_back(static_cast<char>(i * 7));
    }
    write_file(dir / "bin.dat", bin);
    write_file(dir / "vol.ctl", "ANIM01 2314 *\n"
                                "sysvtoc       vtoc   trk 5\n"
                                "ANIM.TEXT     text   hello.txt  trk 1 0 0 ps fb 80 800\n"
                                "ANIM.BIN      seq    bin.dat    trk 1 0 0 ps f 512 512\n"
                                "ANIM.LIB      empty  trk 10 0 5 po fb 80 3120\n");
    run_tool("dasdload", "vol.ctl anim.2314 3", dir.path());
    ASSERT_TRUE(std::filesystem::exists(dir / "anim.2314"));
    {
        dev::CkdImage image = dev::CkdImage::open(dir / "anim.2314");
        ImageVolumeStore store(image);
        Volume volume(store);
        EXPECT_EQ(volume.label().volser, "ANIM01");
        const auto datasets = volume.datasets();
        ASSERT_EQ(datasets.size(), 3u);
        EXPECT_EQ(datasets[0].f1.dsname, "ANIM.TEXT");
        EXPECT_TRUE(joined(volume.read_sequential("ANIM.BIN")) == bin);
        const std::vector<Bytes> text = volume.read_sequential("ANIM.TEXT");
        ASSERT_EQ(text.size(), 1u);
        EXPECT_EQ(text[0].size(), 160u);
        EXPECT_EQ(emu::ebcdic_to_latin1(std::span(text[0]).subspan(0, 11)), "hello world");
        EXPECT_TRUE(volume.members("ANIM.LIB").empty());
        // Exactly the known quirks, as notes.
        const CheckReport report = check_pack(image);
        std::string notes;
        for (const Finding& finding : report.findings) {
            notes += finding.text() + "\n";
        }
        EXPECT_TRUE(report.accepted()) << notes;
        EXPECT_NE(notes.find("the DOS bit"), std::string::npos) << notes;
        EXPECT_NE(notes.find("(ANIM.TEXT) DS1LSTAR points at the EOF record"), std::string::npos)
            << notes;
        EXPECT_NE(notes.find("(ANIM.BIN) DS1LSTAR points at the EOF record"), std::string::npos)
            << notes;
        // A member (STOW changes no space), then an allocation: OS/360's rule for the DOS bit,
        // the F5 rebuilt from the extents and the bit cleared. Hercules reads both.
        volume.put_member("ANIM.LIB", "HELLO", {test::pattern(3120, 1), test::pattern(880, 2)});
        volume.put_sequential("ANIM.MORE", DatasetAttributes{dsorg_ps, recfm_f, 512, 512}, {},
                              {test::pattern(512, 9)});
        EXPECT_EQ(volume.format4().vtoc_indicators & vtoci_dos, 0);
        const CheckReport after = check_pack(image);
        EXPECT_TRUE(after.accepted());
        for (const Finding& finding : after.findings) {
            EXPECT_EQ(finding.message.find("DOS bit"), std::string::npos) << finding.text();
        }
    }
    EXPECT_TRUE(run_tool("dasdcat", "-i " + quoted(dir / "anim.2314") + " 'ANIM.LIB/HELLO'") ==
                joined({test::pattern(3120, 1), test::pattern(880, 2)}));
    const std::string ls = run_tool("dasdls", "-hdr " + quoted(dir / "anim.2314"));
    EXPECT_NE(ls.find("ANIM.BIN"), std::string::npos) << ls;
    EXPECT_NE(ls.find("ANIM.MORE"), std::string::npos) << ls;
    run_tool("dasdseq", quoted(dir / "anim.2314") + " ANIM.MORE", dir.path());
    EXPECT_TRUE(read_file(dir / "ANIM.MORE") == joined({test::pattern(512, 9)}));
}

TEST(Hercules, DasdinitAloneIsNoVtocHereEither) {
    ScratchDir dir;
    run_tool("dasdinit", quoted(dir / "t.2314") + " 2314 VOL001");
    ASSERT_TRUE(std::filesystem::exists(dir / "t.2314"));
    dev::CkdImage image = dev::CkdImage::open(dir / "t.2314");
    const CheckReport report = check_pack(image);
    ASSERT_FALSE(report.accepted());
    EXPECT_NE(report.findings.back().text().find("does not name a record"), std::string::npos)
        << report.findings.back().text();
    EXPECT_EQ(run_tool("dasdls", quoted(dir / "t.2314")).find("ANIM"), std::string::npos);
}

} // namespace
} // namespace emu::dasd
