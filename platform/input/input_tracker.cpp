#include "platform/input/input_tracker.h"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace shizuku {
namespace {

constexpr int kHeader = 3;  // '0', station, status
constexpr int kField = 7;   // Sxxx.xx
constexpr double kInch = 2.54;

bool RecordChar(char c) {
  return (c >= '0' && c <= '9') || c == ' ' || c == '-' || c == '+' || c == '.';
}

// One fixed-width field: spaces, an optional sign, digits with at most one point.
bool ParseField(const char* f, double* out) {
  int i = 0;
  while (i < kField && f[i] == ' ') ++i;
  bool negative = false;
  if (i < kField && (f[i] == '-' || f[i] == '+')) negative = f[i++] == '-';
  double v = 0, scale = 0;
  int digits = 0;
  for (; i < kField; ++i) {
    const char c = f[i];
    if (c >= '0' && c <= '9') {
      v = v * 10 + (c - '0');
      if (scale > 0) scale *= 10;
      ++digits;
    } else if (c == '.' && scale == 0) {
      scale = 1;
    } else {
      return false;
    }
  }
  if (digits == 0) return false;
  if (scale > 0) v /= scale;
  *out = negative ? -v : v;
  return true;
}

}  // namespace

int Tracker_ParseRecord(const char* line, int length, bool centimetres, TrackerSample* out) {
  const int full = kHeader + 6 * kField, short_record = kHeader + 3 * kField;
  if (length != full && length != short_record) {
    // Shorter than a record and made of record characters only: a piece of one.
    if (length > full) return -1;
    for (int i = 0; i < length; ++i) {
      if (!RecordChar(line[i]) && !(i == 2 && line[0] == '0')) return -1;
    }
    return 0;
  }
  if (line[0] != '0' || line[1] < '1' || line[1] > '4') return -1;
  const char status = line[2];
  if (!(status == ' ' || (status >= 'A' && status <= 'Z') || (status >= 'a' && status <= 'z'))) {
    return -1;
  }
  const int fields = (length - kHeader) / kField;
  double v[6] = {0, 0, 0, 0, 0, 0};
  for (int k = 0; k < fields; ++k) {
    if (!ParseField(line + kHeader + k * kField, &v[k])) return -1;
  }
  TrackerSample s{};
  s.station = line[1] - '0';
  s.status = status;
  const double unit = centimetres ? 1.0 : kInch;
  for (int k = 0; k < 3; ++k) s.pos_cm[k] = v[k] * unit;
  s.has_angles = fields == 6;
  s.az = v[3], s.el = v[4], s.roll = v[5];
  *out = s;
  return 1;
}

void TrackerParser_Init(TrackerParser* p, int station, bool centimetres) {
  *p = TrackerParser{};
  p->station = station;
  p->centimetres = centimetres;
}

namespace {

void EndLine(TrackerParser* p) {
  int len = p->length;
  if (len > 0 && p->line[len - 1] == '\r') --len;
  p->length = 0;
  if (p->overlong) {
    p->overlong = false;
    return;  // counted when it overflowed
  }
  if (len == 0) return;
  TrackerSample s{};
  const int k = Tracker_ParseRecord(p->line, len, p->centimetres, &s);
  if (k < 0) {
    ++p->garbage;
  } else if (k == 0) {
    ++p->partial;
  } else if (s.station != p->station) {
    ++p->other_station;
  } else {
    p->last = s;
    ++p->records;
  }
}

}  // namespace

void TrackerParser_Feed(TrackerParser* p, const uint8_t* bytes, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    const char c = static_cast<char>(bytes[i]);
    if (c == '\n') {
      EndLine(p);
      continue;
    }
    if (p->overlong) continue;
    if (p->length >= kTrackerLineMax - 1) {
      p->overlong = true;
      p->length = 0;
      ++p->garbage;
      continue;
    }
    p->line[p->length++] = c;
  }
}

void TrackerParser_Drop(TrackerParser* p) {
  if (p->length > 0 && !p->overlong) ++p->partial;
  p->length = 0;
  p->overlong = false;
}

void Tracker_ToWorld(const TrackerCalibration& c, const TrackerSample& s, double pos[3],
                     double ang[3]) {
  for (int k = 0; k < 3; ++k) {
    const int a = c.axes[k];
    const int idx = (a < 0 ? -a : a) - 1;
    const double v = idx >= 0 && idx < 3 ? s.pos_cm[idx] : 0.0;
    pos[k] = c.origin[k] + c.scale * (a < 0 ? -v : v);
  }
  ang[0] = c.angle_sign[0] * s.roll;
  ang[1] = c.angle_sign[1] * s.el;
  ang[2] = c.angle_sign[2] * s.az;
}

void Tracker_CalibrateOrigin(TrackerCalibration* c, const TrackerSample& s, const double world[3]) {
  double pos[3], ang[3];
  for (int k = 0; k < 3; ++k) c->origin[k] = 0;
  Tracker_ToWorld(*c, s, pos, ang);
  for (int k = 0; k < 3; ++k) c->origin[k] = world[k] - pos[k];
}

bool Tracker_ParseAxes(const char* text, int axes[3]) {
  int out[3];
  bool used[3] = {false, false, false};
  const char* s = text;
  for (int k = 0; k < 3; ++k) {
    int sign = 1;
    if (*s == '-' || *s == '+') sign = *s++ == '-' ? -1 : 1;
    if (*s < 'x' || *s > 'z') return false;
    const int idx = *s++ - 'x';
    if (used[idx]) return false;
    used[idx] = true;
    out[k] = sign * (idx + 1);
    if (k < 2 && *s++ != ',') return false;
  }
  if (*s != 0) return false;
  for (int k = 0; k < 3; ++k) axes[k] = out[k];
  return true;
}

unsigned Tracker_BaudConstant(int baud) {
  switch (baud) {
    case 2400:
      return B2400;
    case 4800:
      return B4800;
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    default:
      return 0;
  }
}

const char* Tracker_SetupCommands(bool centimetres) {
  // c: stop continuous output while setting up; F: ASCII records; O2,4,1: position,
  // angles, CR LF; u/U: centimetres/inches; C: continuous output.
  return centimetres ? "cFO2,4,1\ruC" : "cFO2,4,1\rUC";
}

namespace {

bool OpenLine(TrackerDevice* t) {
  const unsigned speed = Tracker_BaudConstant(t->config.baud);
  const int fd = open(t->path, O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    const int e = errno;
    // A directory (or a path through a file) never becomes a serial line: hopeless, as a
    // file is. A path that does not exist yet may (the adapter not plugged in): retried.
    t->not_a_line = e == EISDIR || e == ENOTDIR;
    snprintf(t->error, sizeof t->error, "tracker: cannot open %s: %s%s", t->path, strerror(e),
             t->not_a_line ? " (not a serial line)" : "");
    return false;
  }
  struct termios tio;
  if (tcgetattr(fd, &tio) != 0) {
    const int e = errno;
    snprintf(t->error, sizeof t->error, "tracker: %s is not a serial line: %s", t->path,
             strerror(e));
    t->not_a_line = e == ENOTTY;
    close(fd);
    return false;
  }
  cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD | CS8;
  tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS);
  // Reads never wait (O_NONBLOCK: no data is EAGAIN). VMIN = 1 keeps a read of 0 bytes for
  // a hang-up: with VMIN = 0 a tty returns 0 whenever no byte is waiting.
  tio.c_cc[VMIN] = 1;
  tio.c_cc[VTIME] = 0;
  cfsetispeed(&tio, static_cast<speed_t>(speed));
  cfsetospeed(&tio, static_cast<speed_t>(speed));
  if (tcsetattr(fd, TCSANOW, &tio) != 0) {
    snprintf(t->error, sizeof t->error, "tracker: cannot set up %s: %s", t->path, strerror(errno));
    close(fd);
    return false;
  }
  tcflush(fd, TCIOFLUSH);
  if (t->config.configure) {
    const char* cmd = Tracker_SetupCommands(t->config.centimetres);
    const size_t len = strlen(cmd);
    if (write(fd, cmd, len) != static_cast<ssize_t>(len)) {
      snprintf(t->error, sizeof t->error, "tracker: cannot write to %s: %s", t->path,
               strerror(errno));
      close(fd);
      return false;
    }
  }
  t->fd = fd;
  ++t->connects;
  t->error[0] = 0;
  return true;
}

}  // namespace

bool TrackerDevice_Open(TrackerDevice* t, const char* path, const TrackerConfig& config,
                        int64_t now_ms, char* error, size_t n) {
  *t = TrackerDevice{};
  t->fd = -1;
  snprintf(t->path, sizeof t->path, "%s", path);
  t->config = config;
  TrackerParser_Init(&t->parser, config.station, config.centimetres);
  if (config.station < 1 || config.station > 4) {
    snprintf(error, n, "tracker: station %d is not 1..4", config.station);
    return false;
  }
  if (Tracker_BaudConstant(config.baud) == 0) {
    snprintf(error, n, "tracker: baud %d is not one of 2400 4800 9600 19200 38400 57600 115200",
             config.baud);
    return false;
  }
  if (!OpenLine(t)) {
    snprintf(error, n, "%s", t->error);
    t->retry_ms = now_ms + kTrackerRetryMs;
    return false;
  }
  return true;
}

bool TrackerDevice_Poll(TrackerDevice* t, int64_t now_ms) {
  if (t->fd < 0) {
    if (t->path[0] == 0) return false;  // an attached line does not come back by itself
    if (now_ms < t->retry_ms) return false;
    if (!OpenLine(t)) {
      t->retry_ms = now_ms + kTrackerRetryMs;
      return false;
    }
  }
  uint8_t buf[512];
  for (;;) {
    const ssize_t got = read(t->fd, buf, sizeof buf);
    if (got > 0) {
      TrackerParser_Feed(&t->parser, buf, static_cast<size_t>(got));
      continue;
    }
    if (got < 0 && (errno == EAGAIN || errno == EINTR)) return true;
    // Unplugged: EIO (a USB adapter pulled, the far end of a pty closed), ENXIO, ENODEV,
    // or end of file on a line that hung up.
    snprintf(t->error, sizeof t->error, "tracker: %s lost: %s", t->path,
             got == 0 ? "hang-up" : strerror(errno));
    close(t->fd);
    t->fd = -1;
    TrackerParser_Drop(&t->parser);
    ++t->unplugs;
    t->retry_ms = now_ms + kTrackerRetryMs;
    return false;
  }
}

void TrackerDevice_AttachFd(TrackerDevice* t, int fd, const TrackerConfig& config) {
  if (t->connects == 0 && t->unplugs == 0) {  // the first line: start from nothing
    *t = TrackerDevice{};
    t->fd = -1;
    TrackerParser_Init(&t->parser, config.station, config.centimetres);
  }
  if (t->fd >= 0 && t->fd != fd) close(t->fd);
  t->config = config;
  t->path[0] = 0;
  t->fd = fd;
  ++t->connects;
  const int flags = fcntl(fd, F_GETFL);
  if (flags >= 0) fcntl(fd, F_SETFL, flags | O_NONBLOCK);
}

void TrackerDevice_Close(TrackerDevice* t) {
  if (t->fd >= 0) close(t->fd);
  t->fd = -1;
  t->path[0] = 0;
}

}  // namespace shizuku
