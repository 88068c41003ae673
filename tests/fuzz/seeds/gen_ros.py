import math, os, shutil, struct, sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # corpus_lib beside this file
from corpus_lib import *
import genpy, rosbag

src = rosbag.Bag(os.path.join(WORK, "sim.bag"))
conn = {c.topic: dict(c.header) for c in src._connections.values()}
msgs = [(topic, m[0], m[1], m[2], t) for topic, m, t in src.read_messages(raw=True)]
src.close()

def shrink(cloud_bytes, keep, rows=1, stamp=None, seq=None):
    c = parse_point_cloud2(cloud_bytes)
    n = c["width"] * c["height"]
    step = c["point_step"]
    idx = pick(range(n), keep)
    data = b"".join(c["data"][i * step:(i + 1) * step] for i in idx)
    return point_cloud2(c["stamp"] if stamp is None else stamp, c["fields"], step, rows, keep // rows, data,
                        seq=c["seq"] if seq is None else seq, frame=c["frame"])

clouds = [m for m in msgs if m[0] == "/velodyne_points"]
tfs = [m for m in msgs if m[0] == "/tf"]

# ---- message bodies ----
put("ros_messages", "point_cloud2_20.bin", shrink(clouds[0][2], 20))
put("ros_messages", "point_cloud2_organized_2x10.bin", shrink(clouds[1][2], 20, rows=2))
c = parse_point_cloud2(clouds[0][2])
put("ros_messages", "point_cloud2_0.bin", point_cloud2(c["stamp"], c["fields"], c["point_step"], 1, 0, b""))
# Ouster-like fields: t in ns (uint32), reflectivity, ring as uint8; 12 points of the same scan.
pts = [struct.unpack_from("<fffff", c["data"], i * c["point_step"]) + struct.unpack_from("<H", c["data"], i * c["point_step"] + 20)
       for i in pick(range(c["width"]), 12)]
fields = [("x", 0, 7, 1), ("y", 4, 7, 1), ("z", 8, 7, 1), ("intensity", 16, 7, 1), ("t", 20, 6, 1),
          ("reflectivity", 24, 4, 1), ("ring", 26, 2, 1)]
data = b"".join(struct.pack("<fffIfIHBx", x, y, z, 0, i, int(t * 1e9), int(i), r) for x, y, z, i, t, r in pts)
put("ros_messages", "point_cloud2_ouster_fields.bin", point_cloud2(c["stamp"], fields, 28, 1, 12, data))
put("ros_messages", "tf_from_bag.bin", tfs[0][2])
put("ros_messages", "tf_two_transforms.bin",
    tf_message(1600000000.1, [("odom", "base_link", (1.2, -0.4, 0.0, 0.0, 0.0, math.sin(0.15), math.cos(0.15))),
                              ("base_link", "velodyne", (0.1, 0.0, 0.8, 0.0, 0.0, 0.0, 1.0))]))
put("ros_messages", "odometry.bin", odometry(1600000000.05, 1.5, -0.25, 0.3, seq=12))
scene = Scene(sim_pcd(0))
packets, period = make_packets(scene, 2, step_deg=1.0, start_az=355.0)
stamps = [1600000000.0 + k * period * 1e-6 for k in range(2)]
put("ros_messages", "velodyne_scan_1.bin", velodyne_scan(stamps[0], packets[:1], stamps[:1]))
put("ros_messages", "velodyne_scan_2.bin", velodyne_scan(stamps[1], packets, stamps, seq=3))
dual, dperiod = make_packets(scene, 2, mode=0x39, step_deg=1.0, start_az=359.0)
put("ros_messages", "velodyne_scan_dual_2.bin", velodyne_scan(stamps[1], dual, stamps, seq=4))

# ---- bags ----
VELODYNE_SCAN_DEF = """# Velodyne LIDAR scan packets.

Header           header         # standard ROS message header
VelodynePacket[] packets        # vector of raw packets

================================================================================
MSG: std_msgs/Header
uint32 seq
time stamp
string frame_id

================================================================================
MSG: velodyne_msgs/VelodynePacket
# Raw Velodyne LIDAR packet.

time stamp              # packet timestamp
uint8[1206] data        # packet contents
"""
ODOMETRY_DEF = """Header header
string child_frame_id
geometry_msgs/PoseWithCovariance pose
geometry_msgs/TwistWithCovariance twist

================================================================================
MSG: std_msgs/Header
uint32 seq
time stamp
string frame_id

================================================================================
MSG: geometry_msgs/PoseWithCovariance
Pose pose
float64[36] covariance

================================================================================
MSG: geometry_msgs/Pose
Point position
Quaternion orientation

================================================================================
MSG: geometry_msgs/Point
float64 x
float64 y
float64 z

================================================================================
MSG: geometry_msgs/Quaternion
float64 x
float64 y
float64 z
float64 w

================================================================================
MSG: geometry_msgs/TwistWithCovariance
Twist twist
float64[36] covariance

================================================================================
MSG: geometry_msgs/Twist
Vector3  linear
Vector3  angular

================================================================================
MSG: geometry_msgs/Vector3
float64 x
float64 y
float64 z
"""
def typed(datatype, md5, definition):
    return type("Raw", (), {"_type": datatype, "_md5sum": md5, "_full_text": definition})

def header_of(topic, datatype, md5, definition):
    return {"topic": topic, "type": datatype, "md5sum": md5, "message_definition": definition}

CLOUD = ("sensor_msgs/PointCloud2", conn["/velodyne_points"]["md5sum"].decode(),
         conn["/velodyne_points"]["message_definition"].decode())
TF = ("tf2_msgs/TFMessage", conn["/tf"]["md5sum"].decode(), conn["/tf"]["message_definition"].decode())
SCAN = ("velodyne_msgs/VelodyneScan", "50804fc9533a0e579e6322c04ae70566", VELODYNE_SCAN_DEF)
ODOM = ("nav_msgs/Odometry", "cd5e73d190d741a2f92e81eda573aca7", ODOMETRY_DEF)

def write_bag(path, items, compression="none", chunk_threshold=768 * 1024):
    with rosbag.Bag(path, "w", compression=compression, chunk_threshold=chunk_threshold) as bag:
        for topic, (datatype, md5, definition), data, t in items:
            bag.write(topic, (datatype, data, md5, typed(datatype, md5, definition)), genpy.Time.from_sec(t), raw=True,
                      connection_header=header_of(topic, datatype, md5, definition))

def cloud_items(points):
    items = []
    for k in range(2):
        t = 1600000000.0 + 0.1 * k
        items.append(("/tf", TF, tf_message(t, [("odom", "velodyne", (0.2 * k, 0.0, 0.8, 0.0, 0.0, 0.0, 1.0))]), t))
        items.append(("/velodyne_points", CLOUD, shrink(clouds[k % 2][2], points, stamp=t, seq=k), t))
    return items

bags = os.path.join(CORPUS, "rosbag")
shutil.copy(os.path.join(WORK, "cli_small.bag"), os.path.join(bags, "cli_convert_2_frames.bag"))
write_bag(os.path.join(bags, "clouds_tf_lz4.bag"), cloud_items(24), compression="lz4")
write_bag(os.path.join(bags, "clouds_tf_bz2.bag"), cloud_items(24), compression="bz2")

scan_items = []
packets, period = make_packets(scene, 4, step_deg=4.0, start_az=340.0)
stamps = [1600000000.0 + k * period * 1e-6 for k in range(4)]
for m in range(2):
    t = stamps[2 * m + 1]
    scan_items.append(("/velodyne_packets", SCAN, velodyne_scan(stamps[2 * m], packets[2 * m:2 * m + 2],
                                                                stamps[2 * m:2 * m + 2], seq=m), t))
for k in range(3):
    t = 1600000000.0 + 0.004 * k
    scan_items.append(("/odom", ODOM, odometry(t, 0.6 * 0.004 * k, 0.0, 0.1, seq=k), t))
scan_items.sort(key=lambda i: i[3])
write_bag(os.path.join(bags, "velodyne_scans_odometry.bag"), scan_items)

# Bags whose recording did not end: no index (index_pos, conn_count and chunk_count 0 in the
# bag header record, the file cut where the index would start), whole or cut inside a chunk.
def fields_of(h):
    out, o = {}, 0
    while o < len(h):
        (l,) = struct.unpack_from("<I", h, o); o += 4
        k, v = h[o:o + l].split(b"=", 1); o += l
        out[k] = v
    return out

def unindexed(data, cut=None):
    magic = b"#ROSBAG V2.0\n"
    o = len(magic)
    (hl,) = struct.unpack_from("<I", data, o)
    h = fields_of(data[o + 4:o + 4 + hl])
    (index_pos,) = struct.unpack("<Q", h[b"index_pos"])
    new = b""
    for k, v in h.items():
        if k == b"index_pos": v = struct.pack("<Q", 0)
        if k in (b"conn_count", b"chunk_count"): v = struct.pack("<I", 0)
        f = k + b"=" + v
        new += struct.pack("<I", len(f)) + f
    assert len(new) == hl
    out = data[:o + 4] + new + data[o + 4 + hl:index_pos]
    return out if cut is None else out[:cut]

def chunk_offsets(data):
    o, out = len(b"#ROSBAG V2.0\n"), []
    while o + 4 <= len(data):
        (hl,) = struct.unpack_from("<I", data, o)
        h = fields_of(data[o + 4:o + 4 + hl])
        (dl,) = struct.unpack_from("<I", data, o + 4 + hl)
        if h.get(b"op") == b"\x05":
            out.append((o, o + 8 + hl + dl))
        o += 8 + hl + dl
    return out

tmp = os.path.join(WORK, "chunked.bag")
write_bag(tmp, cloud_items(24), chunk_threshold=600)
chunked = open(tmp, "rb").read()
whole = unindexed(chunked)
put("rosbag", "unindexed_chunked.bag", whole)
chunks = chunk_offsets(whole)
assert len(chunks) >= 3, len(chunks)
start, end = chunks[-1]
put("rosbag", "unindexed_cut_in_last_chunk.bag", whole[:start + (end - start) * 2 // 3])
write_bag(tmp, scan_items, compression="lz4", chunk_threshold=2000)
lz4 = open(tmp, "rb").read()
put("rosbag", "unindexed_lz4_scans.bag", unindexed(lz4))
