import math, os, struct, bisect

CORPUS = os.environ["PNLIDAR_CORPUS"]
WORK = os.environ["PNLIDAR_WORK"]
ROOT = os.environ["PNLIDAR_ROOT"]

def put(target, name, data):
    path = os.path.join(CORPUS, target, name)
    with open(path, "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())
    return path

# ---- PCD ------------------------------------------------------------------------------------
CODE = {("F", 4): "f", ("F", 8): "d", ("U", 1): "B", ("U", 2): "H", ("U", 4): "I", ("U", 8): "Q",
        ("I", 1): "b", ("I", 2): "h", ("I", 4): "i", ("I", 8): "q"}

class Pcd:
    """A PCD file: fields (name, size, type, count) and points (tuples of field values; a
    field of COUNT > 1 is a tuple)."""
    def __init__(self, fields, points):
        self.fields, self.points = fields, points

def read_pcd(path):
    data = open(path, "rb").read()
    pos, hdr = 0, {}
    while True:
        end = data.index(b"\n", pos)
        line = data[pos:end].decode().strip()
        pos = end + 1
        if not line or line.startswith("#"):
            continue
        w = line.split()
        hdr[w[0]] = w[1:]
        if w[0] == "DATA":
            break
    assert hdr["DATA"] == ["binary"], hdr["DATA"]
    names = hdr["FIELDS"]
    sizes = [int(s) for s in hdr["SIZE"]]
    counts = [int(c) for c in hdr.get("COUNT", ["1"] * len(names))]
    fields = list(zip(names, sizes, hdr["TYPE"], counts))
    fmt = "<" + "".join(CODE[(t, s)] * c for _, s, t, c in fields)
    step = struct.calcsize(fmt)
    n = int(hdr["POINTS"][0])
    pts = [struct.unpack_from(fmt, data, pos + k * step) for k in range(n)]
    return Pcd(fields, pts)

def _flat(p, fields):
    out = []
    for v, (_, _, _, c) in zip(p, fields):
        out.extend(v if c > 1 else [v])
    return out

def lzf_compress(data, literal_only=False):
    """LZF as liblzf writes it (PCL's binary_compressed): runs of 1..32 literals after a control
    byte 0..31, back references of 3..264 bytes up to 8192 back."""
    out, lit, table, i, n = bytearray(), bytearray(), {}, 0, len(data)
    def flush():
        while lit:
            chunk = lit[:32]
            out.append(len(chunk) - 1)
            out.extend(chunk)
            del lit[:32]
    while i < n:
        if not literal_only and i + 2 < n:
            key = data[i:i + 3]
            ref = table.get(key)
            table[key] = i
            if ref is not None and i - ref - 1 < 8192:
                off, length, limit = i - ref - 1, 3, min(264, n - i)
                while length < limit and data[ref + length] == data[i + length]:
                    length += 1
                flush()
                l = length - 2
                if l < 7:
                    out.append((l << 5) | (off >> 8))
                else:
                    out.append((7 << 5) | (off >> 8))
                    out.append(l - 7)
                out.append(off & 0xFF)
                for k in range(i + 1, i + length):
                    if k + 2 < n:
                        table[data[k:k + 3]] = k
                i += length
                continue
        lit.append(data[i])
        i += 1
    flush()
    return bytes(out)

def lzf_decompress(src, size):
    out, i = bytearray(), 0
    while i < len(src):
        c = src[i]; i += 1
        if c < 32:
            out.extend(src[i:i + c + 1]); i += c + 1
        else:
            l = c >> 5
            if l == 7:
                l += src[i]; i += 1
            ref = len(out) - ((c & 0x1F) << 8) - src[i] - 1; i += 1
            for _ in range(l + 2):
                out.append(out[ref]); ref += 1
    assert len(out) == size
    return bytes(out)

def fmt_value(v, t):
    if t == "F":
        if not math.isfinite(v):
            return "nan" if v != v else ("inf" if v > 0 else "-inf")
        if v == int(v) and abs(v) < 1e15:
            return str(int(v))
        return "%.9g" % v
    return str(int(v))

def pcd_bytes(pcd, encoding, width=None, height=1, literal_only=False, version="0.7", comment=True):
    fields, pts = pcd.fields, pcd.points
    n = len(pts)
    width = n // height if width is None else width
    head = ""
    if comment:
        head += "# .PCD v0.7 - Point Cloud Data file format\n"
    head += "VERSION %s\n" % version
    head += "FIELDS " + " ".join(f[0] for f in fields) + "\n"
    head += "SIZE " + " ".join(str(f[1]) for f in fields) + "\n"
    head += "TYPE " + " ".join(f[2] for f in fields) + "\n"
    head += "COUNT " + " ".join(str(f[3]) for f in fields) + "\n"
    head += "WIDTH %d\nHEIGHT %d\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS %d\nDATA %s\n" % (width, height, n, encoding)
    fmt = "<" + "".join(CODE[(t, s)] * c for _, s, t, c in fields)
    if encoding == "binary":
        return head.encode() + b"".join(struct.pack(fmt, *_flat(p, fields)) for p in pts)
    if encoding == "ascii":
        lines = []
        for p in pts:
            vals = []
            for v, (_, _, t, c) in zip(p, fields):
                for x in (v if c > 1 else [v]):
                    vals.append(fmt_value(x, t))
            lines.append(" ".join(vals))
        return (head + "".join(l + "\n" for l in lines)).encode()
    assert encoding == "binary_compressed"
    body = bytearray()  # field-major: every point's value of field 1, then of field 2, ...
    for j, (_, s, t, c) in enumerate(fields):
        code = "<" + CODE[(t, s)] * c
        for p in pts:
            v = p[j]
            body += struct.pack(code, *(v if c > 1 else [v]))
    body = bytes(body)
    packed = lzf_compress(body, literal_only)
    assert lzf_decompress(packed, len(body)) == body
    return head.encode() + struct.pack("<II", len(packed), len(body)) + packed

def pick(points, k):
    """k points spread evenly over the list, in order."""
    if k >= len(points):
        return list(points)
    return [points[(i * len(points)) // k] for i in range(k)]

def cut_points(pcd, labelled=20, background=20):
    """Points of people (instance > 0) and of everything else, spread over the scan, in scan order."""
    names = [f[0] for f in pcd.fields]
    inst = names.index("instance")
    people = [i for i, p in enumerate(pcd.points) if p[inst] > 0]
    rest = [i for i, p in enumerate(pcd.points) if p[inst] <= 0]
    keep = sorted(pick(people, labelled) + pick(rest, background))
    return [pcd.points[i] for i in keep]

def sim_pcd(frame=0, folder="sim"):
    return read_pcd(os.path.join(WORK, folder, "%06d.pcd" % frame))

# ---- Velodyne packets -------------------------------------------------------------------------
PACKET = 1206
VLP32C_ELEVATION = [-25.0, -1.0, -1.667, -15.639, -11.31, 0.0, -0.667, -8.843, -7.254, 0.333, -0.333,
                    -6.148, -5.333, 1.333, 0.667, -4.0, -4.667, 1.667, 1.0, -3.667, -3.333, 3.333,
                    2.333, -2.667, -3.0, 7.0, 4.667, -2.333, -2.0, 15.0, 10.333, -1.333]

class Scene:
    """Ranges of a simulated VLP-16 scan by ring and Velodyne azimuth (degrees clockwise from
    the front), to fill packets with distances the decoder turns back into the same room."""
    def __init__(self, pcd):
        names = [f[0] for f in pcd.fields]
        ix, iy, iz, ii, ir = (names.index(k) for k in ("x", "y", "z", "intensity", "ring"))
        rings = {}
        for p in pcd.points:
            az = math.degrees(math.atan2(-p[iy], p[ix])) % 360.0
            d = math.sqrt(p[ix] ** 2 + p[iy] ** 2 + p[iz] ** 2)
            rings.setdefault(p[ir], []).append((az, d, int(p[ii])))
        self.rings = {r: sorted(v) for r, v in rings.items()}
        self.keys = {r: [a for a, _, _ in v] for r, v in self.rings.items()}
        self.elev = {r: -15.0 + 2 * r for r in self.rings}  # VLP-16: ring 0 at -15 deg, 2 deg apart

    def lookup(self, ring, az):
        v, keys = self.rings[ring], self.keys[ring]
        k = bisect.bisect_left(keys, az % 360.0) % len(v)
        _, d, i = v[k]
        return d, i

    def ring_of_elevation(self, el):
        return min(self.elev, key=lambda r: abs(self.elev[r] - el))

def vlp16_ring(laser):
    return laser // 2 if laser % 2 == 0 else 8 + laser // 2

def make_packets(scene, count, model="vlp16", mode=0x37, start_az=350.0, step_deg=0.4, start_us=1000000,
                 resolution=None):
    """Velodyne data packets of `count` x 12 blocks, each block `step_deg` on from the last
    firing (dual mode: two blocks, last and strongest, per firing)."""
    dual = mode == 0x39
    product = 0x22 if model == "vlp16" else 0x28
    res = resolution or (0.002 if model == "vlp16" else 0.004)
    period = (110.592 if model == "vlp16" else 55.296) * (6 if dual else 12)
    out, firing = [], 0
    for n in range(count):
        p = bytearray(PACKET)
        for b in range(12):
            f = firing + (b // 2 if dual else b)
            az = (start_az + f * step_deg) % 360.0
            a = int(round(az * 100)) % 36000
            o = b * 100
            p[o:o + 4] = bytes([0xFF, 0xEE, a & 0xFF, a >> 8])
            for c in range(32):
                if model == "vlp16":
                    ring = vlp16_ring(c % 16)
                    caz = az + (step_deg / 2 if c >= 16 else 0.0)
                else:
                    ring = scene.ring_of_elevation(VLP32C_ELEVATION[c])
                    caz = az
                d, refl = scene.lookup(ring, caz)
                raw = int(round(d / res))
                if dual and b % 2 == 1 and c % 3 == 1:
                    raw = max(raw - 150, 1)  # the strongest return nearer than the last one
                if raw > 0xFFFF:
                    raw = 0
                q = o + 4 + 3 * c
                p[q:q + 3] = bytes([raw & 0xFF, raw >> 8, refl & 0xFF])
        us = int(round(start_us + n * period)) % 3600000000
        p[1200:1204] = struct.pack("<I", us)
        p[1204] = mode
        p[1205] = product
        out.append(bytes(p))
        firing += 6 if dual else 12
    return out, period

def position_packet(us):
    p = bytearray(512)
    p[198:202] = struct.pack("<I", us)
    p[202] = 2  # PPS locked
    nmea = b"$GPRMC,120000,A,5313.8100,N,00032.9400,W,000.0,000.0,130920,000.0,E,A*2C\r\n"
    p[206:206 + len(nmea)] = nmea
    return bytes(p)

def ipv4_udp(payload, port, src_port=None, ident=0):
    udp = struct.pack(">HHHH", src_port or port, port, 8 + len(payload), 0) + payload
    total = 20 + len(udp)
    hdr = bytearray(struct.pack(">BBHHHBBH4s4s", 0x45, 0, total, ident, 0x4000, 64, 17, 0,
                                bytes([192, 168, 1, 201]), bytes([255, 255, 255, 255])))
    s = sum(struct.unpack(">10H", bytes(hdr)))
    s = (s & 0xFFFF) + (s >> 16)
    s = (s & 0xFFFF) + (s >> 16)
    hdr[10:12] = struct.pack(">H", (~s) & 0xFFFF)
    return bytes(hdr) + udp

SENSOR_MAC = bytes([0x60, 0x76, 0x88, 0x10, 0x20, 0x30])

def ethernet(ip, vlan=None):
    head = b"\xff" * 6 + SENSOR_MAC
    if vlan is not None:
        head += struct.pack(">HH", 0x8100, vlan)
    return head + b"\x08\x00" + ip

def linux_sll(ip):
    return struct.pack(">HHH", 1, 1, 6) + SENSOR_MAC + b"\x00\x00" + b"\x08\x00" + ip

def linux_sll2(ip):
    return struct.pack(">HHIHBB", 0x0800, 0, 2, 1, 1, 6) + SENSOR_MAC + b"\x00\x00" + ip

def null_loopback(ip):
    return struct.pack("<I", 2) + ip

def arp_frame():
    return b"\xff" * 6 + SENSOR_MAC + b"\x08\x06" + struct.pack(">HHBBH", 1, 0x0800, 6, 4, 1) + SENSOR_MAC + \
        bytes([192, 168, 1, 201]) + b"\x00" * 6 + bytes([192, 168, 1, 77])

def pcap_file(records, link, nanosecond=False, big_endian=False, snaplen=65535):
    e = ">" if big_endian else "<"
    magic = 0xA1B23C4D if nanosecond else 0xA1B2C3D4
    out = struct.pack(e + "IHHiIII", magic, 2, 4, 0, 0, snaplen, link)
    for t, frame in records:
        sec = int(t)
        frac = int(round((t - sec) * (1e9 if nanosecond else 1e6)))
        out += struct.pack(e + "IIII", sec, frac, len(frame), len(frame)) + frame
    return out

# ---- ROS 1 serialization ----------------------------------------------------------------------
class Ros1:
    def __init__(self):
        self.b = bytearray()
    def u8(self, v): self.b += struct.pack("<B", v); return self
    def u32(self, v): self.b += struct.pack("<I", v); return self
    def f64(self, v): self.b += struct.pack("<d", v); return self
    def string(self, s):
        s = s.encode() if isinstance(s, str) else s
        self.u32(len(s)); self.b += s; return self
    def time(self, t):
        sec = int(t)
        return self.u32(sec).u32(int(round((t - sec) * 1e9)))
    def header(self, seq, stamp, frame):
        return self.u32(seq).time(stamp).string(frame)
    def raw(self, data): self.b += data; return self
    def pose(self, x, y, z, qx, qy, qz, qw):
        for v in (x, y, z, qx, qy, qz, qw): self.f64(v)
        return self

def velodyne_scan(stamp, packets, packet_stamps, seq=0):
    w = Ros1().header(seq, stamp, "velodyne").u32(len(packets))
    for p, t in zip(packets, packet_stamps):
        w.time(t).raw(p)
    return bytes(w.b)

def odometry(stamp, x, y, yaw, seq=0):
    w = Ros1().header(seq, stamp, "odom").string("base_link")
    w.pose(x, y, 0.0, 0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))
    for k in range(36):
        w.f64(0.01 if k % 7 == 0 else 0.0)   # pose covariance, a diagonal
    for v in (0.6, 0.0, 0.0, 0.0, 0.0, 0.05):
        w.f64(v)                              # twist
    for k in range(36):
        w.f64(0.02 if k % 7 == 0 else 0.0)
    return bytes(w.b)

def tf_message(stamp, transforms, seq=0):
    w = Ros1().u32(len(transforms))
    for parent, child, pose in transforms:
        w.header(seq, stamp, parent).string(child).pose(*pose)
    return bytes(w.b)

def point_cloud2(stamp, fields, point_step, rows, width, data, seq=0, frame="velodyne", dense=True):
    w = Ros1().header(seq, stamp, frame).u32(rows).u32(width).u32(len(fields))
    for name, offset, datatype, count in fields:
        w.string(name).u32(offset).u8(datatype).u32(count)
    w.u8(0).u32(point_step).u32(point_step * width).u32(len(data)).raw(data).u8(1 if dense else 0)
    return bytes(w.b)

def parse_point_cloud2(d):
    o = 0
    seq, sec, nsec, l = struct.unpack_from("<IIII", d, o); o += 16
    frame = d[o:o + l].decode(); o += l
    h, w, nf = struct.unpack_from("<III", d, o); o += 12
    fields = []
    for _ in range(nf):
        (l,) = struct.unpack_from("<I", d, o); o += 4
        name = d[o:o + l].decode(); o += l
        off, dt, cnt = struct.unpack_from("<IBI", d, o); o += 9
        fields.append((name, off, dt, cnt))
    be, ps, rs, dl = struct.unpack_from("<BIII", d, o); o += 13
    data = d[o:o + dl]
    return dict(seq=seq, stamp=sec + nsec * 1e-9, frame=frame, height=h, width=w, fields=fields,
                point_step=ps, row_step=rs, data=data)
