#pragma once
// How long a CAN or CAN FD frame occupies the bus, worst case (maximum bit
// stuffing), so that the virtual bus, its load statistics and the schedule
// analysis all use the same numbers.
//
// Classic CAN (Davis, Burns, Bril, Lukkien 2007, eq. 1, with the 3-bit
// interframe space included): bits = g + 8 s + 13 + floor((g + 8 s - 1) / 4),
// g = 34 (11-bit id) or 54 (29-bit id), s = payload bytes.
//
// CAN FD (ISO 11898-1:2015 frame layout):
//   nominal-rate bits: arbitration A = 17 (SOF, 11-bit id, RRS, IDE, FDF, res,
//     BRS) or 36 (29-bit id adds SRR and 18 bits), its worst-case stuff bits
//     floor((A - 1) / 4), and the tail of 13 (CRC delimiter, ACK, ACK
//     delimiter, 7 EOF, 3 IFS).
//   data-rate bits (all at the nominal rate when BRS is off): ESI + DLC (5),
//     8 s payload, the rest of the dynamic stuff bits
//     floor((A + 5 + 8 s - 1) / 4) - floor((A - 1) / 4), the stuff count (4),
//     the CRC (17 bits up to 16 bytes, 21 above) and its fixed stuff bits
//     ceil((4 + crc) / 4) (one before the stuff count, one after every 4 bits).
//   Putting as many stuff bits as possible in the slow phase makes this the
//   worst case the layout allows.
#include <cstdint>

#include "hal/can_frame.hpp"

namespace wbc::hal {

struct CanBitTiming {
  uint32_t nominal_bit_rate_bps = 1000000;  ///< arbitration phase (and all of a classic frame)
  uint32_t data_bit_rate_bps = 5000000;     ///< FD data phase when BRS is set
};

struct FrameBits {
  uint32_t nominal_bits = 0;  ///< bits sent at the nominal rate
  uint32_t data_bits = 0;     ///< bits sent at the data rate (0 for classic or FD without BRS)
};

FrameBits WorstCaseFrameBits(const CanFrame& frame);

/// Worst-case time on the bus in nanoseconds, including the interframe space.
uint64_t WorstCaseFrameDurationNs(const CanFrame& frame, const CanBitTiming& timing);

/// The same for a frame described only by its shape (schedule analysis).
uint64_t WorstCaseFrameDurationNs(bool fd, bool bit_rate_switch, bool extended_id, uint8_t payload_bytes,
                                  const CanBitTiming& timing);

}  // namespace wbc::hal
