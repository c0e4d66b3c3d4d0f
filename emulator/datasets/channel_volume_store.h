// The OS/360 volume code's record-level interface (emulator/dasd/volume_store.h) run online:
// every call is a channel program built in emulated core, started on a 2314 drive through the
// supervisor and timed by the drive (seek, rotation, transfer). The CCW sequences are those of
// OS/360's direct-access channel programs (IBM OS/360 Data Management for System Programmers,
// GC28-6550; the 2314's codes in docs/disk-2314.md).
#pragma once

#include "devices/disk_2314/disk_2314.h"
#include "emulator/dasd/volume_store.h"
#include "emulator/supervisor/channel_program.h"
#include "emulator/supervisor/supervisor.h"

#include <cstdint>

namespace emu {

class ChannelVolumeStore : public emu::dasd::VolumeStore {
public:
    // The drive at address, with its pack mounted. Allocates its CCW area and its track buffer
    // in the supervisor's resident region (once: the store lives as long as the mount).
    ChannelVolumeStore(Supervisor& supervisor, DeviceAddress address, dev::Disk2314& drive);

    std::uint16_t cylinders() const override;
    dev::CkdTrack read_track(std::uint16_t cylinder, std::uint16_t head) override;
    std::optional<emu::dasd::FoundRecord> search_key(emu::dasd::TrackNumber first,
                                                     emu::dasd::TrackNumber last,
                                                     std::span<const std::uint8_t> key) override;
    void write_key_data(std::uint16_t cylinder, std::uint16_t head, std::uint8_t record,
                        std::span<const std::uint8_t> key,
                        std::span<const std::uint8_t> data) override;
    void write_records(std::uint16_t cylinder, std::uint16_t head, std::uint8_t from_record,
                       std::span<const dev::CkdRecord> records) override;
    void sync() override;

    // The data of record (cylinder, head, record), at most max_bytes: one channel program
    // (Seek, Search ID Equal, TIC, Read Data). Throws InputError when there is no such record.
    std::vector<std::uint8_t> read_data(std::uint16_t cylinder, std::uint16_t head,
                                        std::uint8_t record, std::uint16_t max_bytes);

    // Channel programs run so far, and their emulated time.
    // Records (cylinder, head, first), first+1, ... read straight into core from `address`
    // onwards, lengths[i] bytes of record first+i (fewer than the record holds is allowed: SLI):
    // one channel program, Seek, Search ID Equal, TIC, then command-chained Read Data CCWs, each
    // reading the record after the last. How a loader reads a program into its load address.
    // A CCW whose count is `exact` (non-zero) is issued without SLI, so a record of any other
    // length ends the program with incorrect length (an InputError naming the record).
    IoResult read_into(std::uint16_t cylinder, std::uint16_t head, std::uint8_t first,
                       std::span<const std::uint16_t> lengths, std::uint32_t address,
                       std::uint16_t exact = 0);

    std::uint64_t programs() const { return m_programs; }
    Ticks io_ns() const { return m_io_ns; }

private:
    struct Counts {
        std::vector<dev::CkdCount> counts; // R1 onwards
        bool reached_index = false;
    };

    IoResult run();
    // The seek argument and, after it, the search argument CCHHR (record 0 unless given).
    void put_seek(std::uint16_t cylinder, std::uint16_t head, std::uint8_t record = 0);
    // A search on that argument and the TIC back to it.
    void add_search(ChannelProgramWriter& program, std::uint8_t command, std::uint16_t length);
    Counts read_counts(std::uint16_t cylinder, std::uint16_t head);
    bool no_record_found(const IoResult& result) const;
    bool end_of_cylinder(const IoResult& result) const;
    [[noreturn]] void fail(const char* what, std::uint16_t cylinder, std::uint16_t head,
                           const IoResult& result) const;

    Supervisor& m_supervisor;
    DeviceAddress m_address;
    dev::Disk2314& m_drive;
    std::uint32_t m_ccw_area = 0;  // the channel programs
    std::uint32_t m_arguments = 0; // seek and search arguments, the file mask
    std::uint32_t m_buffer = 0;    // one track's counts, keys and data
    std::uint64_t m_programs = 0;
    Ticks m_io_ns = 0;
};

} // namespace emu
