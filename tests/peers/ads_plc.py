#!/usr/bin/env python3
"""A PLC stand-in for tests/hil.rs: pyads' third-party ADS test server (PyPI pyads 3.6)
with a handler that plays the PLC's part.

- It declares the PLC variables of a layout (the shipped one by default) before any
  client connects, and answers an unknown symbol with ADS error 0x710 (the bare test server
  would kill the connection instead: one of its flaws, worked around here, not in the twin).
- Its "PLC program" runs on every write of the sensor array: a proportional luff loop
  towards --luff-target-rad, so that control data crosses ADS both ways.
- Its latency test toggles the test bit every 100 ms and times how long the twin takes to
  return it (the spec's section 4.1.1, measured on the PLC's side).
- Faults on request: --freeze-after S answers one read late (after --freeze-s), --nan-after
  S sends a NaN slew effort from then on, --overdrive-after S a luff effort of 1.7,
  --sequence writes a cycle counter, --replay-after S sends one old frame then (its
  sequence 10 behind, a slew effort of 0.77 found in no other frame), and --refuse-sum
  answers ADS sum writes with ADS error 0x701 (service not supported).
- It notes, on its own side, the simulated time (the twin's adsMotion slot 12) of the
  newest frame it had when it answered its last read: the last command it sent. On
  SIGTERM it stops answering first, then writes what it saw, so that nothing it sent is
  missing from the file.
- It writes what it saw as JSON to --stats every 100 ms and when it ends (SIGTERM).
- --spec-plc plays the spec's PLC (appendix C, section 3.4) against the twin's `spec`
  layout: it declares only the spec's two arrays, writes eq. 4.2's waves (m; and a roll of
  --roll-amplitude-rad, rad) into adsOutput[0..5] at every read, from its own clock since
  the first read; reads adsInput in the spec's units (angles in degrees, joystick 0
  negated, -F_x); and closes a proportional luff loop in degrees (--luff-target-deg) with
  a constant telescope effort (--telescope-effort), as the spec's bumper holds the tip.
"""

import argparse
import json
import math
import os
import random
import signal
import struct
import sys
import threading
import time

from pyads import constants
from pyads.testserver import AdsTestServer, AdvancedHandler, PLCVariable
from pyads.testserver.handler import AmsResponseData

OUT = "P_Unity.adsOutput"  # PLC -> twin
IN = "P_Unity.adsInput"  # twin -> PLC
MOTION = "P_Unity.adsMotion"  # twin -> PLC

ap = argparse.ArgumentParser()
ap.add_argument("--port", type=int, required=True)
ap.add_argument("--stats", required=True)
ap.add_argument("--luff-target-rad", type=float, default=0.0)
ap.add_argument("--gain", type=float, default=3.0)
ap.add_argument("--input-length", type=int, default=16, help="REALs in adsInput (16 = right)")
ap.add_argument("--no-motion", action="store_true", help="do not declare adsMotion")
ap.add_argument("--spec-plc", action="store_true", help="play the spec's PLC (see above)")
ap.add_argument("--luff-target-deg", type=float, default=0.0)
ap.add_argument("--telescope-effort", type=float, default=0.0)
ap.add_argument("--roll-amplitude-rad", type=float, default=0.0)
ap.add_argument(
    "--motion-faults",
    action="store_true",
    help="--spec-plc: a NaN heave from 1.0 to 1.2 s, then 1 m more heave from 2.0 to 2.05 s",
)
ap.add_argument(
    "--silent-unknown",
    action="store_true",
    help="answer an unknown symbol's lookup with nothing (as pyads' bare test server does)",
)
ap.add_argument("--freeze-after", type=float, default=None)
ap.add_argument("--freeze-s", type=float, default=0.3)
ap.add_argument("--nan-after", type=float, default=None)
ap.add_argument("--overdrive-after", type=float, default=None, help="luff effort 1.7 from then")
ap.add_argument("--sequence", action="store_true", help="a cycle counter in adsOutput[14]")
ap.add_argument("--replay-after", type=float, default=None, help="one old frame then")
ap.add_argument("--refuse-sum", action="store_true", help="refuse ADS sum writes (0x701)")
ap.add_argument(
    "--hostile",
    type=int,
    default=None,
    help="seed: every read fills the command slots 6-12 with random REALs (NaN, infinities, "
    "subnormals, huge values, ordinary ones) and the sequence slot 14 jumps back at times",
)
args = ap.parse_args()
if args.spec_plc:
    args.no_motion = True

lock = threading.Lock()
state = {
    "writes": 0,
    "reads": 0,
    "last_input": None,
    "last_motion": None,
    "toggles": 0,
    "latencies_ms": [],
    "froze": False,
    # From adsMotion: the lowest supply pressure (slot 13), the twin's alarm bits seen
    # (slot 14), and the longest wall time the twin's sim_time_s (slot 12) stood still.
    "min_supply_bar": None,
    "twin_alarm_bits": 0,
    "longest_frozen_sim_time_s": 0.0,
    # The PLC's side of its commands: reads answered, and the twin's simulated time of the
    # newest frame in hand when it answered the last one (before a freeze: the last one
    # answered in time).
    "commands": 0,
    "last_command_sim_s": None,
    "last_command_before_freeze_sim_s": None,
    "frozen_request_sim_s": None,
    "replayed_at_sim_s": None,
    "sum_writes": 0,
    "single_writes": 0,
    "sum_writes_refused": 0,
    # --hostile: per effort slot (6, 7, 8), how many times it turned non-finite and how
    # many times it went beyond [-1, 1] while finite (onsets, frame to frame); sequence
    # slots sent lower than one sent before.
    "nonfinite_onsets": [0, 0, 0],
    "overrange_onsets": [0, 0, 0],
    "sequence_jumps_back": 0,
    # --spec-plc: the last waves written (its time since the first read, then surge, sway,
    # heave, roll, pitch, yaw), and the largest |[11] - [12]| seen (telescope B twice).
    "last_waves": None,
    "telescope_b_mismatch": 0.0,
}
hostile = random.Random(args.hostile) if args.hostile is not None else None
last_sent = None
HOSTILE = [float("nan"), float("inf"), float("-inf"), 1.0e-45, -1.0e-45, 3.0e38, -3.0e38, 0.0, 1.0, -1.0]


def hostile_frame(v):
    """Random REALs in every command slot, and a sequence that sometimes jumps back."""
    global sequence
    for k in range(6, 13):
        v[k] = hostile.choice(HOSTILE) if hostile.random() < 0.5 else hostile.uniform(-5.0, 5.0)
    if args.sequence:
        if hostile.random() < 0.1:
            v[14] = float(sequence - hostile.randint(1, 50))
            state["sequence_jumps_back"] += 1
        else:
            v[14] = float(sequence)
dying = threading.Event()
sim_time_seen = None
bit = 0.0
toggled_at = None
started = None
sequence = 0


def reals(b):
    return list(struct.unpack("<%df" % (len(b) // 4), b))


class Plc(AdvancedHandler):
    def handle_request(self, request):
        global started, sequence, last_sent
        command_id = struct.unpack("<H", request.ams_header.command_id)[0]
        data = request.ams_header.data
        if dying.is_set():
            time.sleep(3600)  # ending: nothing more is answered
        group = struct.unpack("<I", data[:4])[0] if len(data) >= 4 else None
        if command_id == constants.ADSCOMMAND_READWRITE:
            if group in (constants.ADSIGRP_SYM_HNDBYNAME, constants.ADSIGRP_SYM_INFOBYNAMEEX):
                wlen = struct.unpack("<I", data[12:16])[0]
                name = data[16 : 16 + wlen].decode().strip("\x00")
                try:
                    self.get_variable_by_name(name)
                except KeyError:
                    if args.silent_unknown:
                        time.sleep(3600)  # this request is never answered
                    flags = struct.unpack("<H", request.ams_header.state_flags)[0] | 1
                    return AmsResponseData(
                        struct.pack("<H", flags),
                        request.ams_header.error_code,
                        struct.pack("<I", 0x710),
                    )
        if command_id == constants.ADSCOMMAND_READWRITE and group == constants.ADSIGRP_SUMUP_WRITE:
            if args.refuse_sum:
                with lock:
                    state["sum_writes_refused"] += 1
                flags = struct.unpack("<H", request.ams_header.state_flags)[0] | 1
                return AmsResponseData(
                    struct.pack("<H", flags),
                    request.ams_header.error_code,
                    struct.pack("<I", 0x701),
                )
            with lock:
                state["sum_writes"] += 1
            return self.sum_write(request, data)
        if command_id == constants.ADSCOMMAND_WRITE:
            with lock:
                state["single_writes"] += 1
        if command_id == constants.ADSCOMMAND_READ:
            now = time.monotonic()
            if started is None:
                started = now
            with lock:
                state["reads"] += 1
            late = (
                args.freeze_after is not None
                and not state["froze"]
                and now - started > args.freeze_after
            )
            if late:
                with lock:
                    state["froze"] = True
                    state["last_command_before_freeze_sim_s"] = state["last_command_sim_s"]
                    # The twin's simulated time when the unanswered request came: its
                    # newest frame's, plus the wall time since that frame arrived.
                    state["frozen_request_sim_s"] = sim_time_seen[0] + (now - sim_time_seen[1])
                time.sleep(args.freeze_s)  # a reply after the client's timeout
            out = self.get_variable_by_name(OUT)
            v = reals(out.value)
            v[15] = bit
            if args.spec_plc:
                waves = eq_4_2(now - started)
                if args.motion_faults and 1.0 <= now - started < 1.2:
                    waves[2] = float("nan")
                if args.motion_faults and 2.0 <= now - started < 2.05:
                    waves[2] += 1.0
                v[0:6] = waves
                with lock:
                    state["last_waves"] = [now - started] + waves
            replay = (
                args.replay_after is not None
                and state["replayed_at_sim_s"] is None
                and now - started > args.replay_after
                and sequence > 20
            )
            if args.sequence:
                sequence += 1
                v[14] = float(sequence)
            if args.nan_after is not None and now - started > args.nan_after:
                v[6] = float("nan")
            if args.overdrive_after is not None and now - started > args.overdrive_after:
                v[7] = 1.7
            sent = list(v)
            if replay:
                sent[6], sent[14] = 0.77, float(sequence - 10)
            if hostile is not None:
                with lock:
                    hostile_frame(sent)
                    # Round to REAL first: that is what crosses the wire.
                    sent = list(struct.unpack("<16f", struct.pack("<16f", *sent)))
                    for i in range(3):
                        x, before = sent[6 + i], last_sent[6 + i] if last_sent else 0.0
                        if not math.isfinite(x) and math.isfinite(before):
                            state["nonfinite_onsets"][i] += 1
                        over = math.isfinite(x) and abs(x) > 1.0
                        was_over = math.isfinite(before) and abs(before) > 1.0
                        if over and not was_over:
                            state["overrange_onsets"][i] += 1
                    last_sent = sent
            out.value = struct.pack("<16f", *sent)
            response = super().handle_request(request)
            out.value = struct.pack("<16f", *v)
            with lock:
                if not late:
                    state["commands"] += 1
                    state["last_command_sim_s"] = sim_time_seen[0] if sim_time_seen else None
                if replay:
                    state["replayed_at_sim_s"] = state["last_command_sim_s"]
            return response
        response = super().handle_request(request)
        if command_id == constants.ADSCOMMAND_WRITE:
            self.after_write(data)
        return response

    def sum_write(self, request, data):
        # The test server's own sum write looks variables up by index group and offset, not
        # by handle (its flaw): TwinCAT takes handles there (index group 0xF005).
        n = struct.unpack("<I", data[4:8])[0]
        wlen = struct.unpack("<I", data[12:16])[0]
        body = data[16 : 16 + wlen]
        offset = 12 * n
        for i in range(n):
            group, handle, size = struct.unpack("<III", body[12 * i : 12 * i + 12])
            value = body[offset : offset + size]
            offset += size
            self.get_variable_by_handle(handle).value = value
            self.after_write(struct.pack("<II", group, handle))
        flags = struct.unpack("<H", request.ams_header.state_flags)[0] | 1
        content = struct.pack("<I", 4 * n) + bytes(4 * n)
        return AmsResponseData(
            struct.pack("<H", flags), request.ams_header.error_code, bytes(4) + content
        )

    def after_write(self, data):
        group, offset = struct.unpack("<II", data[:8])
        if group != constants.ADSIGRP_SYM_VALBYHND:
            return
        var = self.get_variable_by_handle(offset)
        v = reals(var.value)
        with lock:
            if var.name == MOTION:
                state["last_motion"] = v
                note_motion(v)
                return
            if var.name != IN:
                return
            state["writes"] += 1
            state["last_input"] = v
            if toggled_at is not None and v[15] == bit and state["pending"]:
                state["latencies_ms"].append((time.monotonic() - toggled_at) * 1e3)
                state["pending"] = False
        # The PLC program: a proportional luff loop on the luff angle (slot 5), in rad, or in
        # degrees as the spec's PLC has it.
        if args.spec_plc:
            with lock:
                state["telescope_b_mismatch"] = max(state["telescope_b_mismatch"], abs(v[11] - v[12]))
            error = math.radians(args.luff_target_deg - v[5])
        else:
            error = args.luff_target_rad - v[5]
        effort = max(-1.0, min(1.0, args.gain * error))
        out = self.get_variable_by_name(OUT)
        o = reals(out.value)
        o[6], o[7], o[8] = 0.0, effort, args.telescope_effort
        out.value = struct.pack("<16f", *o)


def eq_4_2(t):
    """The spec's normal waves (eq. 4.2): surge, sway, heave in m; a roll in rad if asked."""
    return [
        0.25 * math.sin(0.07 * math.pi * t),
        0.25 * math.sin(0.06 * math.pi * t),
        math.sin(0.05 * math.pi * t),
        args.roll_amplitude_rad * math.sin(0.1 * math.pi * t),
        0.0,
        0.0,
    ]


def note_motion(v):
    global sim_time_seen
    now = time.monotonic()
    low = state["min_supply_bar"]
    state["min_supply_bar"] = v[13] if low is None else min(low, v[13])
    state["twin_alarm_bits"] |= int(v[14])
    if sim_time_seen is None or v[12] != sim_time_seen[0]:
        sim_time_seen = (v[12], now)
    else:
        frozen = now - sim_time_seen[1]
        state["longest_frozen_sim_time_s"] = max(state["longest_frozen_sim_time_s"], frozen)


def toggler():
    global bit, toggled_at
    while True:
        time.sleep(0.1)
        if started is None:
            continue
        with lock:
            bit = 1.0 - bit
            toggled_at = time.monotonic()
            state["toggles"] += 1
            state["pending"] = True


def dump(final=False):
    """Writes the stats atomically. Each thread writes its own temporary file (two writers
    sharing one could truncate the other's after it was written), and once the peer is
    stopping only the final dump replaces the file."""
    with lock:
        text = json.dumps(state)
    tmp = "%s.%d.tmp" % (args.stats, threading.get_ident())
    with open(tmp, "w") as f:
        f.write(text)
    if dying.is_set() and not final:
        os.remove(tmp)
        return
    os.replace(tmp, args.stats)


def dumper():
    while True:
        time.sleep(0.1)
        # The test server keeps every request it ever got (its flaw): an hour at 3 kHz
        # would fill the memory.
        server.request_history.clear()
        dump()


state["pending"] = False
handler = Plc()
handler.add_variable(PLCVariable(OUT, bytes(64), constants.ADST_REAL32, "ARRAY [0..15] OF REAL"))
n = args.input_length
handler.add_variable(
    PLCVariable(IN, bytes(4 * n), constants.ADST_REAL32, "ARRAY [0..%d] OF REAL" % (n - 1))
)
if not args.no_motion:
    handler.add_variable(
        PLCVariable(MOTION, bytes(64), constants.ADST_REAL32, "ARRAY [0..15] OF REAL")
    )
server = AdsTestServer(handler=handler, ip_address="127.0.0.1", port=args.port, logging=False)


def stop(*_):
    dying.set()
    time.sleep(0.02)  # a read being answered notes itself before its reply goes out
    dump(final=True)
    os._exit(0)


signal.signal(signal.SIGTERM, stop)
server.server.listen(5)
server.start()
threading.Thread(target=toggler, daemon=True).start()
threading.Thread(target=dumper, daemon=True).start()
# The server thread listens once started; give it a moment, then say so.
time.sleep(0.2)
print("ready", flush=True)
while True:
    time.sleep(1)
