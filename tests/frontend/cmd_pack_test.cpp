// `m44 pack` as the operator runs it: init, ls, put (text, binary, members), get, check, and
// the bad inputs (a wrong header, a truncated image, a bad name, a line longer than LRECL).
#include "frontend/cmd_pack.h"
#include "tests/emulator/dasd/pack_test_support.h"

namespace emu::dasd {
namespace {

using test::read_file;
using test::ScratchDir;
using test::write_file;

struct PackRun {
    int code = 0;
    std::string out;
    std::string err;
};

PackRun pack(std::vector<std::string> args) {
    testing::internal::CaptureStdout();
    testing::internal::CaptureStderr();
    PackRun run;
    run.code = front::cli::pack_command(args);
    run.out = testing::internal::GetCapturedStdout();
    run.err = testing::internal::GetCapturedStderr();
    return run;
}

TEST(PackCommand, InitPutLsGetCheck) {
    ScratchDir dir;
    const std::string p = (dir / "a.2314").string();
    ASSERT_EQ(pack({"init", p, "ANIM01"}).code, 0);
    EXPECT_FALSE(std::filesystem::exists(p + ".init"));
    write_file(dir / "script.txt", "FRAME 000  MOVE 10,20\nFRAME 001  DRAW 30,40\n\nEND\n");
    const PackRun put = pack({"put", p, "ANIM.SCRIPT", (dir / "script.txt").string()});
    ASSERT_EQ(put.code, 0) << put.err;
    std::string binary;
    for (int i = 0; i < 5000; ++i) {
        binary.push_back(static_cast<char>(i * 31));
    }
    write_file(dir / "blob.bin", binary);
    ASSERT_EQ(pack({"put", p, "ANIM.BLOB", (dir / "blob.bin").string(), "--binary"}).code, 0);
    ASSERT_EQ(pack({"put", p, "ANIM.LIB", (dir / "script.txt").string(), "--member", "FIRST"}).code,
              0);
    ASSERT_EQ(pack({"put", p, "ANIM.BINLIB", (dir / "blob.bin").string(), "--member", "SECOND",
                    "--binary", "--recfm", "FB", "--lrecl", "100"})
                  .code,
              0);
    // A member whose records do not fit the PDS's DCB is refused.
    const PackRun wrong = pack({"put", p, "ANIM.LIB", (dir / "blob.bin").string(), "--member",
                                "THIRD", "--binary", "--recfm", "FB", "--lrecl", "100"});
    EXPECT_EQ(wrong.code, 1);
    EXPECT_NE(wrong.err.find("LRECL 80"), std::string::npos) << wrong.err;
    const PackRun ls = pack({"ls", p});
    ASSERT_EQ(ls.code, 0);
    EXPECT_NE(ls.out.find("VOLSER=ANIM01"), std::string::npos) << ls.out;
    EXPECT_NE(ls.out.find("ANIM.SCRIPT"), std::string::npos);
    EXPECT_NE(ls.out.find(" PS    FB    80    3520"), std::string::npos) << ls.out;
    EXPECT_NE(ls.out.find(" PS     U     0    7294"), std::string::npos) << ls.out;
    EXPECT_NE(ls.out.find(" PO    FB    80    3520"), std::string::npos) << ls.out;
    ASSERT_EQ(pack({"get", p, "ANIM.SCRIPT", (dir / "back.txt").string()}).code, 0);
    EXPECT_EQ(read_file(dir / "back.txt"), read_file(dir / "script.txt"));
    ASSERT_EQ(pack({"get", p, "ANIM.BLOB", (dir / "back.bin").string(), "--binary"}).code, 0);
    EXPECT_TRUE(read_file(dir / "back.bin") == binary);
    ASSERT_EQ(pack({"get", p, "ANIM.LIB(FIRST)", (dir / "m1.txt").string()}).code, 0);
    EXPECT_EQ(read_file(dir / "m1.txt"), read_file(dir / "script.txt"));
    ASSERT_EQ(pack({"get", p, "ANIM.BINLIB(SECOND)", (dir / "m2.bin").string(), "--binary"}).code,
              0);
    EXPECT_TRUE(read_file(dir / "m2.bin") == binary);
    const PackRun check = pack({"check", p});
    EXPECT_EQ(check.code, 0) << check.out;
    EXPECT_NE(check.out.find("0 error(s), 0 note(s): accepted"), std::string::npos) << check.out;
}

TEST(PackCommand, VariableRecordsRoundTrip) {
    ScratchDir dir;
    const std::string p = (dir / "a.2314").string();
    ASSERT_EQ(pack({"init", p, "VAR001"}).code, 0);
    std::string text;
    for (int i = 0; i < 300; ++i) {
        text += std::string(static_cast<std::size_t>(i % 70), 'X') + "#" + std::to_string(i) + "\n";
    }
    write_file(dir / "v.txt", text);
    for (const char* recfm : {"V", "VB"}) {
        const std::string name = std::string("VAR.") + recfm;
        ASSERT_EQ(pack({"put", p, name, (dir / "v.txt").string(), "--recfm", recfm}).code, 0);
        ASSERT_EQ(pack({"get", p, name, (dir / "back.txt").string()}).code, 0);
        EXPECT_EQ(read_file(dir / "back.txt"), text) << recfm;
    }
    EXPECT_EQ(pack({"check", p}).code, 0);
}

TEST(PackCommand, BadInputsAreClearErrors) {
    ScratchDir dir;
    const std::string p = (dir / "a.2314").string();
    ASSERT_EQ(pack({"init", p, "ANIM01"}).code, 0);
    EXPECT_EQ(pack({"init", p, "ANIM01"}).code, 1); // exists
    write_file(dir / "long.txt", std::string(81, 'A') + "\n");
    PackRun run = pack({"put", p, "LONG", (dir / "long.txt").string()});
    EXPECT_EQ(run.code, 1);
    EXPECT_NE(run.err.find("line 1 is 81 characters; LRECL is 80"), std::string::npos) << run.err;
    run = pack({"put", p, "bad.name", (dir / "long.txt").string()});
    EXPECT_NE(run.err.find("bad.name"), std::string::npos) << run.err;
    write_file(dir / "ok.txt", "A\n");
    ASSERT_EQ(pack({"put", p, "OK", (dir / "ok.txt").string()}).code, 0);
    run = pack({"put", p, "OK", (dir / "ok.txt").string()});
    EXPECT_NE(run.err.find("already"), std::string::npos) << run.err;
    run = pack({"get", p, "NOT.THERE", (dir / "x").string()});
    EXPECT_EQ(run.code, 1);
    EXPECT_FALSE(std::filesystem::exists(dir / "x"));
    // A wrong header and a truncated image.
    std::string bytes = read_file(p);
    bytes[0] = 'X';
    write_file(dir / "hdr.2314", bytes);
    run = pack({"check", (dir / "hdr.2314").string()});
    EXPECT_EQ(run.code, 1);
    EXPECT_NE(run.err.find("hdr.2314"), std::string::npos) << run.err;
    write_file(dir / "short.2314", read_file(p).substr(0, 1000000));
    run = pack({"ls", (dir / "short.2314").string()});
    EXPECT_EQ(run.code, 1);
    EXPECT_NE(run.err.find("truncated"), std::string::npos) << run.err;
    EXPECT_EQ(pack({"frobnicate"}).code, 2);
    EXPECT_EQ(pack({"check", p}).code, 0);
}

} // namespace
} // namespace emu::dasd
