// A Polhemus ISOTRAK II / FASTRAK motion tracker on a serial line (ASCII output records).
//
// Record (one station): byte 1 '0', byte 2 the station ('1'..'4'), byte 3 a status code
// (space, or a letter), then the fields of the output list, 7 characters each (`Sxxx.xx`:
// sign, digits, point), then CR LF. The output list the device is set to (`O2,4,1`) gives
// position x y z and azimuth elevation roll: 3 + 6 x 7 = 45 characters and CR LF. A record
// with the position only (3 fields) is accepted too. Fields can touch ("13.98-0.9712"), so
// they are cut by width, never by white space.
//
// Bad input never stops the parser: a line that is not a record is counted as garbage, a
// line cut short (the first line after connecting, or at an unplug) as partial, and a
// line longer than any record is dropped up to its end; records of other stations are
// counted and skipped.
//
// Units: the device sends inches unless it was sent 'u' (then centimetres); the parser
// converts to cm. Angles are degrees.
#pragma once

#include <cstddef>
#include <cstdint>

namespace shizuku {

constexpr int kTrackerLineMax = 128;  ///< longer lines cannot be records

struct TrackerSample {
  int station;          ///< 1..4
  char status;          ///< the status byte (' ' when all is well)
  double pos_cm[3];     ///< x y z in the tracker's frame, cm
  double az, el, roll;  ///< degrees
  bool has_angles;
};

/// Parses one line without its CR LF. 1: a record; 0: a record cut short (partial);
/// -1: not a record (garbage). `centimetres`: the device sends cm (else inches).
int Tracker_ParseRecord(const char* line, int length, bool centimetres, TrackerSample* out);

struct TrackerParser {
  int station;  ///< the station this parser keeps
  bool centimetres;
  char line[kTrackerLineMax];
  int length;
  bool overlong;  ///< dropping the rest of a line that was too long
  TrackerSample last;
  uint64_t records;  ///< records of the station kept
  uint64_t other_station, garbage, partial;
};

void TrackerParser_Init(TrackerParser* p, int station, bool centimetres);
/// Bytes from the device, any split. Complete records update `last` and `records`.
void TrackerParser_Feed(TrackerParser* p, const uint8_t* bytes, size_t n);
/// The line being read is lost (the device went away): counted as partial if not empty.
void TrackerParser_Drop(TrackerParser* p);

/// Mapping of tracker samples into the world: world = origin + scale * (axes applied to the
/// position in cm). axes[k] = 1 + index of the tracker axis that gives world axis k, negative
/// to flip it: {1, 2, 3} is the identity, {2, -3, -1} takes world x from tracker y, world y
/// from -z and world z from -x (a source lying flat with its x axis towards the user).
/// The angles map as theta = roll, phi = elevation, psi = azimuth (each times its sign).
struct TrackerCalibration {
  double origin[3] = {0, 0, 0};  ///< cm, world position of the tracker's origin
  double scale = 1;              ///< world cm per tracker cm
  int axes[3] = {1, 2, 3};
  int angle_sign[3] = {1, 1, 1};  ///< theta, phi, psi
};
void Tracker_ToWorld(const TrackerCalibration& c, const TrackerSample& s, double pos[3],
                     double ang[3]);
/// Chooses the origin so that sample `s` maps to world point `world` (the "zero here" step).
void Tracker_CalibrateOrigin(TrackerCalibration* c, const TrackerSample& s, const double world[3]);
/// Parses "x,y,z" / "y,-z,-x" into axes; false if it is not a permutation with signs.
bool Tracker_ParseAxes(const char* text, int axes[3]);

struct TrackerConfig {
  int station = 1;           ///< 1..4
  int baud = 9600;           ///< set by switches on the device: 2400..115200
  bool centimetres = false;  ///< send 'u' and read cm (else inches, the device's default)
  bool configure = true;     ///< on connecting, send the set-up commands (else just listen)
};

/// The tracker on a serial device, read without blocking; reconnects after an unplug.
struct TrackerDevice {
  char path[256];
  TrackerConfig config;
  int fd;  ///< -1 while unplugged
  TrackerParser parser;
  int64_t retry_ms;   ///< when to try to open again
  uint64_t connects;  ///< successful opens
  uint64_t unplugs;   ///< losses of the device (EIO, hang-up, ENODEV)
  char error[384];    ///< why the last open or read failed
  bool not_a_line;    ///< the path is no serial line (a file, /dev/null, a directory): hopeless
};

/// The baud rate's termios constant, or 0 if the rate is not one a tracker uses.
unsigned Tracker_BaudConstant(int baud);
/// Opens and sets up the line (8N1 raw, the configured baud), sends the set-up commands.
/// False with a message if the device cannot be opened now; the device keeps trying in
/// TrackerDevice_Poll either way.
bool TrackerDevice_Open(TrackerDevice* t, const char* path, const TrackerConfig& config,
                        int64_t now_ms, char* error, size_t n);
/// Reads what is there into the parser; on EIO/hang-up closes the line, and while closed
/// tries to open it again every `kTrackerRetryMs`. True while connected.
bool TrackerDevice_Poll(TrackerDevice* t, int64_t now_ms);
/// Uses a line that is already open and set up (a test's pseudo-terminal, a socket) instead
/// of a path; the device does not reopen it after an unplug, but counts it as for a path.
/// Keeps the counters of an earlier line (a replug); `t` must be zero-initialised before
/// its first line.
void TrackerDevice_AttachFd(TrackerDevice* t, int fd, const TrackerConfig& config);
void TrackerDevice_Close(TrackerDevice* t);
constexpr int64_t kTrackerRetryMs = 500;
/// The commands sent on connecting (for tests and docs): ASCII output, the output list,
/// units, continuous output.
const char* Tracker_SetupCommands(bool centimetres);

}  // namespace shizuku
