import math, os, struct, sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # corpus_lib beside this file
from corpus_lib import *

# ---- PCD: 40 points of frame 0 (20 of people, 20 of the room), as our writer lays them out ----
sim = sim_pcd(0)
pts = cut_points(sim)
cut = Pcd(sim.fields, pts)
put("pcd", "binary_40.pcd", pcd_bytes(cut, "binary"))
put("pcd", "ascii_40.pcd", pcd_bytes(cut, "ascii"))
put("pcd", "binary_compressed_40.pcd", pcd_bytes(cut, "binary_compressed"))
put("pcd", "binary_compressed_literal_40.pcd", pcd_bytes(cut, "binary_compressed", literal_only=True))
put("pcd", "binary_0.pcd", pcd_bytes(Pcd(sim.fields, []), "binary", width=0))
# Organized (WIDTH x HEIGHT), no comment line, VERSION .7 as PCL writes it.
put("pcd", "binary_organized_16x2.pcd", pcd_bytes(Pcd(sim.fields, pts[:32]), "binary", height=2,
                                                  version=".7", comment=False))
# x y z only, and the doubles / other field names other drivers write (same points).
names = [f[0] for f in sim.fields]
ix, iy, iz, ii, ir, it, iinst, ilab = (names.index(k) for k in
                                       ("x", "y", "z", "intensity", "ring", "time", "instance", "label"))
dbl = Pcd([("x", 8, "F", 1), ("y", 8, "F", 1), ("z", 8, "F", 1), ("intensity", 1, "U", 1), ("channel", 2, "U", 1),
           ("t", 4, "U", 1)],
          [(p[ix], p[iy], p[iz], int(p[ii]), p[ir], int(round(p[it] * 1e9))) for p in pts])
put("pcd", "binary_double_t_ns.pcd", pcd_bytes(dbl, "binary"))
# velodyne_pointcloud's layout: time relative to the last firing (negative), ring after it.
vp = Pcd([("x", 4, "F", 1), ("y", 4, "F", 1), ("z", 4, "F", 1), ("intensity", 4, "F", 1), ("ring", 2, "U", 1),
          ("time", 4, "F", 1)],
         [(p[ix], p[iy], p[iz], p[ii], p[ir], p[it] - 0.1) for p in pts])
put("pcd", "binary_compressed_velodyne_pointcloud.pcd", pcd_bytes(vp, "binary_compressed"))
# A field of COUNT 3 (field-major blocks of 3 values), a NaN point among them.
cnt = Pcd(sim.fields + [("normal", 4, "F", 3)],
          [p + ((0.0, 0.0, 1.0),) for p in pts[:12]] +
          [(float("nan"),) + pts[12][1:] + ((0.0, 1.0, 0.0),)] +
          [p + ((1.0, 0.0, 0.0),) for p in pts[13:24]])
put("pcd", "binary_compressed_count3_nan.pcd", pcd_bytes(cnt, "binary_compressed"))
put("pcd", "ascii_count3_nan.pcd", pcd_bytes(cnt, "ascii"))

# Three small frames with their L-CAS labels, for the CLI's own bag (pnlidar convert -> .bag).
os.makedirs(os.path.join(WORK, "small", "label"), exist_ok=True)
for f in range(2):
    s = sim_pcd(f)
    with open(os.path.join(WORK, "small", "%06d.pcd" % f), "wb") as out:
        out.write(pcd_bytes(Pcd(s.fields, cut_points(s, 12, 12)), "binary"))
    lab = open(os.path.join(WORK, "sim", "label", "%06d.txt" % f)).read()
    open(os.path.join(WORK, "small", "label", "%06d.txt" % f), "w").write(lab)

# ---- KITTI velodyne: float32 x y z reflectance -----------------------------------------------
def velo(points):
    return b"".join(struct.pack("<ffff", x, y, z, r) for x, y, z, r in points)

def xyzr(p, pcd):
    n = [f[0] for f in pcd.fields]
    return (p[n.index("x")], p[n.index("y")], p[n.index("z")], min(p[n.index("intensity")] / 255.0, 1.0))

def kitti_order(pcd, per_ring):
    """KITTI scan order: each laser's revolution in turn, the top laser first, each from the front
    (azimuth 0) turning left (azimuth rising through 180 deg, then from -180 deg back to 0)."""
    n = [f[0] for f in pcd.fields]
    ix, iy, ir = n.index("x"), n.index("y"), n.index("ring")
    by_ring = {}
    for p in pcd.points:
        by_ring.setdefault(p[ir], []).append(p)
    out = []
    for r in sorted(by_ring, reverse=True):
        ring = sorted(by_ring[r], key=lambda p: math.atan2(p[iy], p[ix]) % (2 * math.pi))
        az = [math.atan2(p[iy], p[ix]) % (2 * math.pi) for p in ring]
        # The points nearest to evenly spread azimuths, half a step off the front.
        chosen = sorted({min(range(len(ring)), key=lambda k: abs(az[k] - (j + 0.5) * 2 * math.pi / per_ring))
                         for j in range(per_ring)})
        ring = [ring[k] for k in chosen]
        out += [xyzr(p, pcd) for p in ring]
    return out

def revolutions(points):
    """The rule of kitti::rings_from_scan_order: how many revolutions the order shows."""
    current, reached_right = 0, False
    prev = math.atan2(points[0][1], points[0][0])
    for x, y, _, _ in points[1:]:
        a = math.atan2(y, x)
        if a < -math.pi / 2:
            reached_right = True
        if reached_right and prev < 0 and a >= 0:
            current += 1
            reached_right = False
        prev = a
    return current + 1

scan = [xyzr(p, sim) for p in pick(sim.points, 250)]
put("kitti_velodyne", "tiny_250.bin", velo(scan))
order16 = kitti_order(sim, 16)
assert revolutions(order16) == 16, revolutions(order16)
put("kitti_velodyne", "vlp16_scan_order_16_revolutions.bin", velo(order16))
sim64 = sim_pcd(0, "sim64")
order64 = kitti_order(sim64, 4)
assert revolutions(order64) == 64, revolutions(order64)
put("kitti_velodyne", "hdl64e_scan_order_64_revolutions.bin", velo(order64))
nan = float("nan")
with_nan = scan[:24]
with_nan[7] = (nan, with_nan[7][1], with_nan[7][2], with_nan[7][3])
with_nan[23] = (with_nan[23][0], float("inf"), with_nan[23][2], 0.5)
put("kitti_velodyne", "tiny_24_nan_inf.bin", velo(with_nan))
put("kitti_velodyne", "empty.bin", b"")
put("kitti_velodyne", "one_point.bin", velo(scan[:1]))

# ---- KITTI calibration (hand-made numbers, KITTI's layout) ------------------------------------
def rot(yaw, pitch, roll):
    cy, sy, cp, sp, cr, sr = math.cos(yaw), math.sin(yaw), math.cos(pitch), math.sin(pitch), math.cos(roll), math.sin(roll)
    return [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr]]

def mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]

AXES = [[0, -1, 0], [0, 0, -1], [1, 0, 0]]          # velo (x fwd, y left, z up) -> cam (x right, y down, z fwd)
R_VC = mul(AXES, rot(0.004, -0.006, 0.002))          # a small misalignment
T_VC = [0.006, -0.075, -0.28]
R0 = rot(0.0015, -0.001, 0.0008)
F, CX, CY = 700.0, 620.0, 185.0
P = [[[F, 0, CX, tx], [0, F, CY, ty], [0, 0, 1, tz]] for tx, ty, tz in
     ((0, 0, 0), (-378.0, 0, 0), (42.0, 0.2, 0.003), (-336.0, 1.5, 0.004))]
T_IV = (rot(0.01, 0.0, 0.0), [-0.81, 0.32, -0.8])

def e(v):
    return "%.6e" % v

def row12(r, t):
    return " ".join(e(r[i][j]) if j < 3 else e(t[i]) for i in range(3) for j in range(4))

def calib_text(colon=True, tracking=False):
    c = ":" if colon else ""
    lines = ["P%d%s %s" % (k, c, " ".join(e(v) for row in P[k] for v in row)) for k in range(4)]
    lines.append("%s%s %s" % ("R_rect" if tracking else "R0_rect", c, " ".join(e(v) for row in R0 for v in row)))
    lines.append("%s%s %s" % ("Tr_velo_cam" if tracking else "Tr_velo_to_cam", c, row12(R_VC, T_VC)))
    lines.append("%s%s %s" % ("Tr_imu_velo" if tracking else "Tr_imu_to_velo", c, row12(*T_IV)))
    return "\n".join(lines) + "\n"

put("kitti_calib", "object.txt", calib_text())
put("kitti_calib", "tracking_spelling.txt", calib_text(colon=False, tracking=True))
minimal = "R0_rect: " + " ".join(e(v) for row in R0 for v in row) + "\nTr_velo_to_cam: " + row12(R_VC, T_VC) + "\n"
put("kitti_calib", "minimal_no_p2.txt", minimal)
put("kitti_calib", "identity_crlf.txt",
    "P2: 7e2 0 620 0 0 7e2 185 0 0 0 1 0\r\nR0_rect: 1 0 0 0 1 0 0 0 1\r\n\r\n"
    "Tr_velo_to_cam: 0 -1 0 0 0 0 -1 0 1 0 0 0\r\nextra_key: 1 2 3\r\n")

# ---- KITTI labels from the simulator's L-CAS labels, in the camera frame of that calibration ----
def to_rect(p):
    c = [sum(R_VC[i][k] * p[k] for k in range(3)) + T_VC[i] for i in range(3)]
    return [sum(R0[i][k] * c[k] for k in range(3)) for i in range(3)]

def project(p):
    u, v, w = (sum(P[2][i][k] * (p + [1])[k] for k in range(4)) for i in range(3))
    return u / w, v / w

def kitti_line(kind, cx, cy, z0, l, w, h, yaw, occluded=0, score=None):
    x, y, z = to_rect([cx, cy, z0])
    ry = -yaw - math.pi / 2
    ry = (ry + math.pi) % (2 * math.pi) - math.pi
    alpha = (ry - math.atan2(x, z) + math.pi) % (2 * math.pi) - math.pi
    corners = []
    for dx in (-l / 2, l / 2):
        for dy in (-w / 2, w / 2):
            for dz in (0, h):
                px = cx + dx * math.cos(yaw) - dy * math.sin(yaw)
                py = cy + dx * math.sin(yaw) + dy * math.cos(yaw)
                corners.append(to_rect([px, py, z0 + dz]))
    if min(c[2] for c in corners) > 0.1:
        uv = [project(c) for c in corners]
        box = [min(u for u, _ in uv), min(v for _, v in uv), max(u for u, _ in uv), max(v for _, v in uv)]
        clipped = [max(0.0, min(1241.0, box[0])), max(0.0, min(374.0, box[1])),
                   max(0.0, min(1241.0, box[2])), max(0.0, min(374.0, box[3]))]
        area = max((box[2] - box[0]) * (box[3] - box[1]), 1e-6)
        trunc = 1.0 - max(0.0, (clipped[2] - clipped[0]) * (clipped[3] - clipped[1])) / area
    else:
        clipped, trunc = [0.0, 0.0, 0.0, 0.0], 1.0
    s = "%s %.2f %d %.2f %.2f %.2f %.2f %.2f %.2f %.2f %.2f %.2f %.2f %.2f %.2f" % (
        kind, min(trunc, 1.0), occluded, alpha, *clipped, h, w, l, x, y, z, ry)
    return s + (" %.4f" % score if score is not None else "")

def lcas(frame):
    out = []
    for line in open(os.path.join(WORK, "sim", "label", "%06d.txt" % frame)):
        w = line.split()
        if len(w) == 11:
            v = [float(x) for x in w[1:10]]
            out.append((w[0], v[0], v[1], v[2], v[3:6], v[6:9], int(w[10])))
    return out

def person_lines(frame, score=None):
    lines = []
    for k, (cls, cx, cy, cz, lo, hi, vis) in enumerate(lcas(frame)):
        lines.append(kitti_line("Pedestrian", cx, cy, lo[2], max(hi[0] - lo[0], 0.3), max(hi[1] - lo[1], 0.3),
                                hi[2] - lo[2], 0.3 * k, occluded=vis,
                                score=None if score is None else score - 0.1 * k))
    return lines

DONTCARE = "DontCare -1 -1 -10 503.89 169.71 590.61 190.13 -1 -1 -1 -1000 -1000 -1000 -10"
others = [kitti_line("Car", 6.5, 2.6, -0.8, 4.1, 1.7, 1.5, 0.05, occluded=1),
          kitti_line("Cyclist", 7.2, -2.5, -0.8, 1.8, 0.6, 1.7, 1.4, occluded=2)]
put("kitti_label", "frame0_pedestrians.txt", "\n".join(person_lines(0)) + "\n")
put("kitti_label", "frame0_mixed.txt", "\n".join(person_lines(0) + others + [DONTCARE]) + "\n")
put("kitti_label", "frame1_with_score.txt", "\n".join(person_lines(1, score=0.93) +
                                                        [kitti_line("Car", 6.5, 2.6, -0.8, 4.1, 1.7, 1.5, 0.05,
                                                                    score=0.41)]) + "\n")
every = [kitti_line(kind, 5.0 + k, -3.0 + 0.7 * k, -0.8, l, w, h, 0.2 * k, occluded=k % 4)
         for k, (kind, l, w, h) in enumerate([("Car", 4.0, 1.6, 1.5), ("Van", 4.8, 1.9, 2.1), ("Truck", 9.0, 2.5, 3.2),
                                              ("Pedestrian", 0.8, 0.6, 1.75), ("Person_sitting", 0.9, 0.6, 1.2),
                                              ("Cyclist", 1.8, 0.6, 1.7), ("Tram", 14.0, 2.6, 3.4),
                                              ("Misc", 1.0, 1.0, 1.0)])]
put("kitti_label", "every_type.txt", "\n".join(every + [DONTCARE, DONTCARE.replace("503.89", "12.40")]))
put("kitti_label", "frame2_crlf_blank_lines.txt", "\r\n".join(person_lines(2) + ["", "  "] + others[:1]) + "\r\n")
put("kitti_label", "empty.txt", "")

# ---- Velodyne packets --------------------------------------------------------------------------
scene = Scene(sim)
T0 = 1600000000.0

def records(packets, period, start=T0, extra=()):
    recs = [(start + k * period * 1e-6, p) for k, p in enumerate(packets)]
    for at, frame in extra:
        recs.insert(at, (recs[max(at - 1, 0)][0] + 0.0001, frame))
    return recs

# VLP-16, Ethernet: 6 packets from 352 deg at 1.4 deg a firing (one wrap through 0), a position
# packet to 8308 and an ARP frame among them.
p, period = make_packets(scene, 6, step_deg=1.4, start_az=352.0)
frames = [ethernet(ipv4_udp(x, 2368, ident=k)) for k, x in enumerate(p)]
recs = records(frames, period, extra=[(4, ethernet(ipv4_udp(position_packet(1003000), 8308, ident=99))),
                                      (5, arp_frame())])
put("pcap", "vlp16_ethernet_position_arp.pcap", pcap_file(recs, 1))
# VLP-16 behind an 802.1Q tag, 13 deg a firing: two wraps, a whole rotation between them.
p, period = make_packets(scene, 3, step_deg=13.0, start_az=340.0, start_us=2000000)
put("pcap", "vlp16_vlan_two_wraps.pcap", pcap_file(records([ethernet(ipv4_udp(x, 2368), vlan=7) for x in p], period), 1))
# Linux cooked capture (113), nanosecond stamps.
p, period = make_packets(scene, 3, step_deg=3.0, start_az=330.0, start_us=3000000)
put("pcap", "vlp16_linux_sll_ns.pcap", pcap_file(records([linux_sll(ipv4_udp(x, 2368)) for x in p], period), 113,
                                                nanosecond=True))
# Raw IPv4 (101), dual return, big-endian file header.
p, period = make_packets(scene, 3, mode=0x39, step_deg=4.0, start_az=350.0, start_us=4000000)
put("pcap", "vlp16_raw_dual_bigendian.pcap", pcap_file(records([ipv4_udp(x, 2368) for x in p], period), 101,
                                                      big_endian=True))
# VLP-32C (product 0x28), Ethernet, strongest; and Linux cooked v2 (276) last return.
p, period = make_packets(scene, 3, model="vlp32c", step_deg=3.0, start_az=340.0, start_us=5000000)
put("pcap", "vlp32c_ethernet.pcap", pcap_file(records([ethernet(ipv4_udp(x, 2368)) for x in p], period), 1))
p, period = make_packets(scene, 3, mode=0x38, step_deg=5.0, start_az=345.0, start_us=6000000)
put("pcap", "vlp16_sll2_last.pcap", pcap_file(records([linux_sll2(ipv4_udp(x, 2368)) for x in p], period), 276))
# BSD loopback (0): three packets, the second captured short (caplen 600 of its length).
p, period = make_packets(scene, 3, step_deg=2.0, start_az=355.0, start_us=7000000)
recs = records([null_loopback(ipv4_udp(x, 2368)) for x in p], period)
short = recs[1][1][:600]
data = pcap_file([recs[0]], 0)
data += struct.pack("<IIII", int(recs[1][0]), 500, len(short), len(recs[1][1])) + short
data += pcap_file([recs[2]], 0)[24:]
put("pcap", "vlp16_loopback_snaplen.pcap", data)
put("pcap", "header_only.pcap", pcap_file([], 1))

# ---- Raw packets: first byte = model (bit 0) and returns ((byte >> 1) % 3: all, last, strongest) ----
def seed(name, choice, body):
    put("velodyne_packets", name, bytes([choice]) + b"".join(body))

p, _ = make_packets(scene, 3, step_deg=3.0, start_az=352.0)
seed("vlp16_strongest_returns_all.bin", 0x00, p)
p, _ = make_packets(scene, 3, mode=0x39, step_deg=3.0, start_az=354.0, start_us=1500000)
seed("vlp16_dual_returns_last.bin", 0x02, p)
seed("vlp16_dual_returns_strongest.bin", 0x04, p)
p, _ = make_packets(scene, 3, model="vlp32c", step_deg=2.0, start_az=356.0)
seed("vlp32c_strongest_returns_all.bin", 0x01, p)
p, _ = make_packets(scene, 3, model="vlp32c", mode=0x39, step_deg=2.0, start_az=357.0)
seed("vlp32c_dual_returns_last.bin", 0x03, p)
p, _ = make_packets(scene, 2, mode=0x38, step_deg=1.2, start_az=359.0)
seed("vlp16_last_mode.bin", 0x00, p)
one, _ = make_packets(scene, 1, step_deg=0.4, start_az=10.0)
ip = ipv4_udp(one[0], 2368)
seed("frame_ethernet_vlan.bin", 0x00, [ethernet(ip, vlan=3)])
seed("frame_linux_sll.bin", 0x00, [linux_sll(ip)])
seed("frame_linux_sll2.bin", 0x00, [linux_sll2(ip)])
seed("frame_loopback.bin", 0x00, [null_loopback(ip)])
seed("frame_raw_ipv4.bin", 0x00, [ip])
