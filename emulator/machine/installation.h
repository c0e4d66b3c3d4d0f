// The installation: one object that owns and wires the whole Model 44 machine room in one typed
// place (storage, clock, channels, devices, supervisor), as a 1972 configuration chart would
// list it. Device addresses follow common S/360 practice (docs/faithfulness.md, "Addresses").
#pragma once

#include "devices/console_1052/console_1052.h"
#include "devices/disk_2314/disk_2314.h"
#include "devices/display_2250/display_2250.h"
#include "devices/plotter_835/calcomp_835.h"
#include "devices/printer_1403/printer_1403.h"
#include "devices/reader_2540/card_reader_2540.h"
#include "devices/tape_2400/tape_2400.h"
#include "emulator/channel/channel.h"
#include "emulator/core/scheduler.h"
#include "emulator/cpu/cost_model.h"
#include "emulator/datasets/dasd_units.h"
#include "emulator/machine/card_segment_library.h"
#include "emulator/services/system_services.h"
#include "emulator/storage/core_storage.h"
#include "emulator/supervisor/overlay_supervisor.h"
#include "emulator/supervisor/supervisor.h"

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace emu {

// The host side of the unit-record devices: where the printer's paper and the console's
// typewriter output go, and where the operator's replies come from.
struct HostBindings {
    std::ostream* printer_paper = nullptr;    // required
    std::ostream* console_paper = nullptr;    // required
    std::istream* console_keyboard = nullptr; // may be null: no operator (replies fail)
};

struct InstallationConfig {
    std::uint32_t storage_bytes = CoreStorage::default_size;
    RegisterOption registers = default_register_option;
    LongPrecision long_precision = LongPrecision::bits56;
    // The Model 44 had one standard multiplexor (channel 0) and up to two high-speed ones.
    int high_speed_channels = 2;
    DeviceAddresses addresses{};
    int disk_drives = 8; // 0 to 8 drives of the one 2314 facility
    int tape_drives = 2;
    // The 835's raster and the lens the film is shot for (the thesis's sign-on asks for the
    // "lens dimensions": 16 mm, 35 mm, TV).
    dev::Plotter835Config plotter{};
    std::uint32_t resident_bytes = 24'576;
    std::uint32_t overlay_bytes = 16'384;
    // The program link-edited for this installation (the animation system's, docs/overlays.md);
    // empty for a bare machine. One that cannot fit the overlay area is refused here.
    OverlayStructure overlay_structure{};

    // Every problem with the configuration, each a sentence naming the field; empty when the
    // configuration is good.
    std::vector<std::string> validate() const;
};

class Installation final : public SystemServices, public DasdUnits {
public:
    // Throws ConfigError listing every problem validate() finds.
    Installation(const InstallationConfig& config, const HostBindings& host);
    ~Installation();
    Installation(const Installation&) = delete;
    Installation& operator=(const Installation&) = delete;

    const InstallationConfig& config() const { return m_config; }
    CoreStorage& storage() override { return m_storage; }
    EventLoop& loop() { return m_loop; }
    Supervisor& supervisor() override { return *m_supervisor; }
    OverlaySupervisor& overlays() override { return *m_overlays; }
    const DeviceAddresses& addresses() const override { return m_config.addresses; }
    const Model44CostModel& cost_model() const { return m_cost_model; }

    Channel& channel(int number);
    int channel_count() const { return static_cast<int>(m_channels.size()); }

    dev::CardReader2540& reader() { return *m_reader; }
    dev::Printer1403& printer() { return *m_printer; }
    dev::Console1052& console() { return *m_console; }
    // Drive n of the 2314 facility, tape drive n; throws ConfigError for one not installed.
    dev::Disk2314& disk(int n) override;
    dev::Tape2400& tape(int n);
    dev::Display2250& display() { return *m_display; }
    dev::CalComp835& plotter() { return *m_plotter; }
    DeviceAddress disk_address(int n) const override;
    DeviceAddress tape_address(int n) const override;

    // The machine room (SystemServices): the operator at the reader, the meters.
    void operator_loads_reader(std::span<const CardImage> deck) override;
    std::uint64_t printer_lines_printed() const override;
    const dev::Display2250Instrument& display_instrument() const override { return *m_display; }

    // Checks the wiring as built: each device answers at its address, data rates fit the
    // channels, and the machine state saves, loads and saves again to the same bytes.
    std::vector<std::string> validate();

    // One snapshot of the whole machine (storage, clock, channels, devices, supervisor).
    void serialize(StateArchive& archive);

    // The configuration chart: channels, addresses, models, rates; and the core map.
    std::string describe() const;

private:
    InstallationConfig m_config;
    CoreStorage m_storage;
    EventLoop m_loop;
    Model44CostModel m_cost_model;
    std::vector<std::unique_ptr<Channel>> m_channels;
    std::unique_ptr<dev::CardReader2540> m_reader;
    std::unique_ptr<dev::Printer1403> m_printer;
    std::unique_ptr<dev::Console1052> m_console;
    std::unique_ptr<dev::Facility2314> m_disks;
    std::vector<std::unique_ptr<dev::Tape2400>> m_tapes;
    std::unique_ptr<dev::Display2250> m_display;
    std::unique_ptr<dev::CalComp835> m_plotter;
    std::unique_ptr<Supervisor> m_supervisor;
    std::unique_ptr<CardSegmentLibrary> m_segment_library;
    std::unique_ptr<OverlaySupervisor> m_overlays;
};

} // namespace emu
