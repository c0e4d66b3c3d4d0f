// Kill tests: a child process puts datasets and PDS members and deletes datasets in a loop and
// is killed (SIGKILL) at a deterministic moment: after its Nth track write (ImageVolumeStore's
// hook), or after N milliseconds. The parent then runs the strict checker, which must accept the
// pack, and reads back every dataset and member whose put had returned (the child reports each
// completion through a pipe before going on). The same pack is reused across kills, so each run
// also starts from the state the previous kill left.
#include "emulator/dasd/pack_checker.h"
#include "pack_test_support.h"

#include <csignal>
#include <iostream>
#include <map>
#include <sys/wait.h>
#include <unistd.h>

namespace emu::dasd {
namespace {

using test::pattern;
using test::ScratchDir;

const DatasetAttributes fb80{dsorg_ps, recfm_f | recfm_blocked, 80, 3520};

std::vector<Bytes> content(int n) {
    std::vector<Bytes> blocks;
    for (int i = 0; i < 1 + n % 5; ++i) {
        blocks.push_back(pattern(3520 - 80 * (i % 3), static_cast<std::uint8_t>(n * 13 + i)));
    }
    return blocks;
}

// The child: operations numbered from first; each completed one is written to the pipe as
// 'P' n, 'M' n or 'D' n.
[[noreturn]] void child(const std::filesystem::path& pack, int first, int fd,
                        std::uint64_t kill_after) {
    try {
        dev::CkdImage image = dev::CkdImage::open(pack);
        ImageVolumeStore store(image);
        if (kill_after > 0) {
            store.set_after_write([kill_after](std::uint64_t writes) {
                if (writes == kill_after) {
                    ::raise(SIGKILL);
                }
            });
        }
        Volume volume(store);
        for (int n = first;; ++n) {
            char kind = 'P';
            if (n % 4 == 3) {
                kind = 'D';
                if (volume.find("K.D" + std::to_string(n - 2))) { // a rerun after a kill
                    volume.remove("K.D" + std::to_string(n - 2));
                }
            } else if (n % 3 == 2) {
                kind = 'M';
                volume.put_member("K.LIB", "M" + std::to_string(n), content(n));
            } else if (!volume.find("K.D" + std::to_string(n))) {
                volume.put_sequential("K.D" + std::to_string(n), fb80,
                                      SpaceRequest{SpaceUnit::tracks, 0, 2, 0}, content(n));
            }
            const char message[5] = {kind, static_cast<char>(n), static_cast<char>(n >> 8),
                                     static_cast<char>(n >> 16), 0};
            if (::write(fd, message, 4) != 4) {
                ::_exit(3);
            }
        }
    } catch (const std::exception& error) {
        const std::string text = std::string("X") + error.what();
        [[maybe_unused]] const auto ignored = ::write(fd, text.data(), text.size());
        ::_exit(2);
    }
}

class KillTest : public ::testing::Test {
protected:
    void SetUp() override {
        dev::CkdImage image = test::new_volume(pack, "KILL01");
        ImageVolumeStore store(image);
        Volume volume(store);
        volume.allocate("K.LIB", DatasetAttributes{dsorg_po, recfm_f | recfm_blocked, 80, 3520},
                        SpaceRequest{SpaceUnit::tracks, 10, 10, 30});
    }

    // Runs one child until it is killed; returns the operations it completed.
    void run_child(std::uint64_t kill_after_writes, int kill_after_ms) {
        int fds[2];
        ASSERT_EQ(::pipe(fds), 0);
        const pid_t pid = ::fork();
        ASSERT_GE(pid, 0);
        if (pid == 0) {
            ::close(fds[0]);
            child(pack, next, fds[1], kill_after_writes);
        }
        ::close(fds[1]);
        if (kill_after_ms > 0) {
            ::usleep(static_cast<useconds_t>(kill_after_ms) * 1000);
            ::kill(pid, SIGKILL);
        }
        std::string received;
        char buffer[256];
        ssize_t n = 0;
        while ((n = ::read(fds[0], buffer, sizeof buffer)) > 0) {
            received.append(buffer, static_cast<std::size_t>(n));
        }
        ::close(fds[0]);
        int status = 0;
        ::waitpid(pid, &status, 0);
        ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
            << "the child ended otherwise: " << received;
        for (std::size_t at = 0; at + 4 <= received.size(); at += 4) {
            const char kind = received[at];
            const int op = static_cast<unsigned char>(received[at + 1]) |
                           static_cast<unsigned char>(received[at + 2]) << 8 |
                           static_cast<unsigned char>(received[at + 3]) << 16;
            ASSERT_EQ(op, next) << "operations out of order";
            if (kind == 'P') {
                datasets[op] = true;
            } else if (kind == 'M') {
                members.push_back(op);
            } else {
                datasets.erase(op - 2);
            }
            ++next;
        }
        // The operation in flight when the kill came may or may not have happened; the next
        // child runs it again (each operation is idempotent).
    }

    void verify() {
        dev::CkdImage image = dev::CkdImage::open(pack);
        const CheckReport report = check_pack(image);
        for (const Finding& finding : report.findings) {
            if (finding.severity == Finding::Severity::error) {
                ADD_FAILURE() << "after op " << next << ": " << finding.text();
            }
        }
        ImageVolumeStore store(image);
        Volume volume(store);
        // The operation in flight at the kill (number next) may or may not have happened.
        const int maybe_deleted = next % 4 == 3 ? next - 2 : -1;
        for (const auto& [n, present] : datasets) {
            const std::string name = "K.D" + std::to_string(n);
            if (n == maybe_deleted) {
                continue;
            }
            ASSERT_TRUE(volume.find(name)) << name << " was put and is gone";
            EXPECT_EQ(volume.read_sequential(name), content(n)) << name;
        }
        for (int n : members) {
            EXPECT_EQ(volume.read_member("K.LIB", "M" + std::to_string(n)), content(n)) << n;
        }
        // A delete that had returned is gone.
        for (int n = 1; n < next; ++n) {
            if (n % 4 == 3 && n - 2 >= 1) {
                EXPECT_FALSE(volume.find("K.D" + std::to_string(n - 2))) << n - 2;
            }
        }
    }

    ScratchDir dir;
    std::filesystem::path pack = dir / "kill.2314";
    int next = 1;
    std::map<int, bool> datasets;
    std::vector<int> members;
};

TEST_F(KillTest, AfterTheNthTrackWrite) {
    // A deterministic schedule of write counts, primes and small numbers so that kills land
    // on every step of the write order (data, DOS bit, DSCBs, F5, F4) of every operation.
    for (std::uint64_t n :
         {1u, 2u, 3u, 4u, 5u, 6u, 7u, 9u, 11u, 13u, 17u, 19u, 23u, 29u, 31u, 37u}) {
        run_child(n, 0);
        verify();
        if (HasFailure()) {
            break;
        }
    }
    EXPECT_GT(next, 20);
    std::cout << "[ kill    ] " << next - 1 << " operations completed over 16 kills\n";
}

TEST_F(KillTest, AfterNMilliseconds) {
    for (int ms : {1, 3, 7, 12, 20, 35}) {
        run_child(0, ms);
        verify();
        if (HasFailure()) {
            break;
        }
    }
}

} // namespace
} // namespace emu::dasd
