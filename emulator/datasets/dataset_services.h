// The supervisor's dataset services for the animation system: datasets on the 2314 packs by
// name, allocated, opened, read and written a block at a time, extended and deleted. Every
// transfer is a channel program to the drive (ChannelVolumeStore), timed by the drive; the
// volume code is OS/360's layout (emulator/dasd). Block access is by relative block number,
// as BDAM-style access to a fixed-block sequential dataset would compute it (IBM OS/360 Data
// Management Services, GC26-3746: the TTR of a block of a fixed-length dataset). Datasets are
// dated by the machine's calendar (emulated days since emu::dasd::installation_epoch), never by the
// host's clock.
#pragma once

#include "emulator/dasd/volume.h"
#include "emulator/datasets/channel_volume_store.h"
#include "emulator/datasets/dasd_units.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace emu {

struct DatasetHandle {
    std::uint32_t value = 0;
};

class DatasetServices {
public:
    explicit DatasetServices(DasdUnits& units) : m_units(units) {}

    // Makes the pack on 2314 drive n available (its VOL1 and VTOC are read through the
    // channel). Throws ConfigError when no pack is mounted, InputError when it holds no volume.
    void mount(int drive);
    std::vector<std::string> volumes() const;

    // A new dataset on the volume of drive n; see emu::dasd::Volume::allocate.
    emu::dasd::DatasetInfo allocate(int drive, const std::string& dsname,
                                    const emu::dasd::DatasetAttributes& attributes,
                                    const emu::dasd::SpaceRequest& space);
    // A whole sequential dataset at once (all or nothing); see emu::dasd::Volume::put_sequential.
    emu::dasd::DatasetInfo put(int drive, const std::string& dsname,
                               const emu::dasd::DatasetAttributes& attributes,
                               const emu::dasd::SpaceRequest& space,
                               const std::vector<emu::dasd::Bytes>& blocks);
    std::vector<emu::dasd::Bytes> read_all(const std::string& dsname);
    emu::dasd::DatasetInfo extend(const std::string& dsname, std::uint32_t tracks = 0);
    // Refused (InputError) while the dataset is open.
    void remove(const std::string& dsname);

    // Opens a fixed-block (RECFM F or FB) sequential dataset on any mounted volume.
    DatasetHandle open(const std::string& dsname);
    void close(DatasetHandle handle);
    // Blocks written, from the dataset's last-block pointer (DS1LSTAR).
    std::uint32_t blocks(DatasetHandle handle) const;
    // Reads or rewrites block n (0 first) in place: one channel program each (Seek, Search ID
    // Equal, TIC, Read Data / Write Data). A block past the end is an InputError naming it, and
    // so is a block of a RECFM F or FB dataset whose length is not BLKSIZE (naming both lengths).
    emu::dasd::Bytes read_block(DatasetHandle handle, std::uint32_t block);
    void write_block(DatasetHandle handle, std::uint32_t block, const emu::dasd::Bytes& data);
    // Blocks first.. read straight into core at `address` onwards, `bytes` in all (the last
    // block may be read in part): one channel program a track (ChannelVolumeStore::read_into).
    // Returns the result of the last program. In a RECFM F or FB dataset a block read whole that is
    // not BLKSIZE long is an InputError naming the dataset, the blocks and the lengths.
    IoResult read_into(DatasetHandle handle, std::uint32_t first, std::uint32_t bytes,
                       std::uint32_t address);
    // Adds blocks after the last (each exactly BLKSIZE bytes) and returns the number of the
    // first one. Each track's new records are one channel program of Write Count Key Data
    // after the record before them (Seek, Set File Mask, Search ID Equal, TIC, Write CKD ...),
    // the end-of-file record moved behind them. When the extents are full the dataset is first
    // extended by its secondary quantity (InputError, nothing written, when it has none or the
    // volume has no room). DS1LSTAR and DS1TRBAL are rewritten in the Format-1 DSCB before the
    // call returns, after the blocks: a kill between leaves DS1LSTAR lagging behind blocks
    // that are written (a checker note), never a DSCB naming a block not yet written.
    std::uint32_t append_blocks(DatasetHandle handle, const std::vector<emu::dasd::Bytes>& blocks);
    std::uint32_t append_block(DatasetHandle handle, const emu::dasd::Bytes& data) {
        return append_blocks(handle, {data});
    }
    // The dataset's tracks (all extents) as the open handle knows them.
    std::uint32_t tracks(DatasetHandle handle) const {
        return static_cast<std::uint32_t>(opened(handle).tracks.size());
    }

private:
    struct Mounted {
        int drive = 0;
        std::unique_ptr<ChannelVolumeStore> store;
        std::unique_ptr<emu::dasd::Volume> volume;
    };
    struct Open {
        std::uint32_t id = 0;
        std::string dsname;
        Mounted* on = nullptr;
        std::vector<emu::dasd::TrackNumber> tracks;
        std::uint32_t per_track = 0;
        std::uint32_t blocks = 0;
        std::uint16_t blksize = 0;
        emu::dasd::DatasetInfo info; // where the F1 is, its extents
    };

    static bool fixed(const Open& open);              // RECFM F or FB: every block BLKSIZE long
    static std::string format_text(const Open& open); // "RECFM FB, BLKSIZE 3520"
    Mounted& volume_of(int drive);
    emu::dasd::DasdDate today() const;
    emu::dasd::Volume& dated(Mounted& mounted);
    std::pair<Mounted*, emu::dasd::DatasetInfo> find(const std::string& dsname);
    const Open& opened(DatasetHandle handle) const;
    Open& opened(DatasetHandle handle);
    void take_extents(Open& open, const emu::dasd::DatasetInfo& info);
    dev::CkdRecord record_at(emu::dasd::TrackNumber track, std::uint8_t record,
                             const emu::dasd::Bytes& data) const;
    std::tuple<std::uint16_t, std::uint16_t, std::uint8_t> where(const Open& open,
                                                                 std::uint32_t block) const;
    // append_blocks in its steps: where the blocks and the end-of-file record go, the tracks
    // written, DS1LSTAR and DS1TRBAL.
    struct AppendPlan {
        std::uint32_t first = 0; // the first and last block appended
        std::uint32_t last = 0;
        std::uint32_t last_track = 0;    // relative track of the last block
        std::uint32_t on_last_track = 0; // blocks on it
        bool eof_shares = false;         // the end-of-file record fits after them
        std::uint32_t eof_track = 0;
    };
    AppendPlan plan_append(const Open& open, std::uint32_t first, std::size_t count) const;
    void write_appended(const Open& open, const AppendPlan& plan,
                        const std::vector<emu::dasd::Bytes>& blocks);
    void set_appended_end(Open& open, const AppendPlan& plan);

    DasdUnits& m_units;
    std::vector<std::unique_ptr<Mounted>> m_mounted;
    std::vector<Open> m_open;
    std::uint32_t m_next_handle = 1;
};

} // namespace emu
