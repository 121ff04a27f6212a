#!/usr/bin/env python3
"""Writes a rosbag2 folder the way rosbag2 does, with Python's own sqlite3.

  write_rosbag2.py MESSAGES.jsonl OUTDIR [--files N] [--compress-messages | --compress-files]
  write_rosbag2.py MESSAGES.jsonl OUTDIR [--compress-files] --mcap FILE [FILE ...]

MESSAGES.jsonl holds one message a line: {"topic", "type", "t" (ns), "data" (base64 CDR),
"zdata" (base64 zstd frame of it)}. With SQLite storage the messages are split by time into N
storage files OUTDIR/NAME_<i>.db3 in rosbag2's schema (Jazzy's: schema, metadata, topics,
messages tables, timestamp index); --compress-messages stores zdata (compression_mode
MESSAGE); --compress-files compresses each storage file whole with the zstd command, as
rosbag2's compression_mode FILE does (NAME_0.db3.zstd). With --mcap the given files (already
in OUTDIR) are listed as MCAP storage.
metadata.yaml (version 8) lists the files, topics and counts.
"""
import base64
import json
import os
import sqlite3
import subprocess
import sys

QOS = "- history: 3\n  depth: 0\n  reliability: 1\n  durability: 2\n"


def main(argv):
    jsonl, outdir = argv[0], argv[1]
    files, compress, compress_files, mcap = 1, False, False, []
    i = 2
    while i < len(argv):
        if argv[i] == "--files":
            files = int(argv[i + 1]); i += 2
        elif argv[i] == "--compress-messages":
            compress = True; i += 1
        elif argv[i] == "--compress-files":
            compress_files = True; i += 1
        elif argv[i] == "--mcap":
            mcap = argv[i + 1:]; break
        else:
            raise SystemExit("unknown option " + argv[i])
    msgs = [json.loads(l) for l in open(jsonl) if l.strip()]
    msgs.sort(key=lambda m: int(m["t"]))
    os.makedirs(outdir, exist_ok=True)
    name = os.path.basename(os.path.normpath(outdir))
    topics = []
    for m in msgs:
        if m["topic"] not in [t[0] for t in topics]:
            topics.append((m["topic"], m["type"]))
    counts = {t: sum(1 for m in msgs if m["topic"] == t) for t, _ in topics}
    entries = []  # (relative path, first ns, last ns, count)
    if mcap:
        for f in mcap:
            entries.append((os.path.basename(f), int(msgs[0]["t"]), int(msgs[-1]["t"]), None))
    else:
        per = (len(msgs) + files - 1) // files
        for k in range(files):
            part = msgs[k * per:(k + 1) * per]
            rel = "%s_%d.db3" % (name, k)
            db = sqlite3.connect(os.path.join(outdir, rel))
            db.executescript("""
                CREATE TABLE schema(schema_version INTEGER PRIMARY KEY, ros_distro TEXT NOT NULL);
                CREATE TABLE metadata(id INTEGER PRIMARY KEY, metadata_version INTEGER NOT NULL, metadata TEXT NOT NULL);
                CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL,
                    serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL,
                    type_description_hash TEXT NOT NULL);
                CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, timestamp INTEGER NOT NULL,
                    data BLOB NOT NULL);
                CREATE INDEX timestamp_idx ON messages (timestamp ASC);
            """)
            db.execute("INSERT INTO schema VALUES (4, 'jazzy')")
            # rosbag2 numbers topics as it first meets them; list them in reverse here so a reader
            # that relies on the order of ids rather than the table's contents shows.
            ids = {}
            for t, ty in reversed(topics):
                ids[t] = len(ids) + 1
                db.execute("INSERT INTO topics VALUES (?, ?, ?, 'cdr', ?, '')", (ids[t], t, ty, QOS))
            for m in part:
                blob = base64.b64decode(m["zdata"] if compress else m["data"])
                db.execute("INSERT INTO messages (topic_id, timestamp, data) VALUES (?, ?, ?)",
                           (ids[m["topic"]], int(m["t"]), blob))
            db.commit()
            db.close()
            entries.append((rel, int(part[0]["t"]), int(part[-1]["t"]), len(part)))
    if compress_files:
        for k, (rel, a, b, n) in enumerate(entries):
            src = os.path.join(outdir, rel)  # rosbag2 names them .zstd (the command's own suffix is .zst)
            subprocess.run(["zstd", "-q", "--rm", "-f", src, "-o", src + ".zstd"], check=True)
            entries[k] = (rel + ".zstd", a, b, n)
    first, last = int(msgs[0]["t"]), int(msgs[-1]["t"])
    y = ["rosbag2_bagfile_information:", "  version: 8",
         "  storage_identifier: %s" % ("mcap" if mcap else "sqlite3"),
         "  duration:", "    nanoseconds: %d" % (last - first),
         "  starting_time:", "    nanoseconds_since_epoch: %d" % first,
         "  message_count: %d" % len(msgs), "  topics_with_message_count:"]
    for t, ty in topics:
        y += ["    - topic_metadata:", "        name: %s" % t, "        type: %s" % ty,
              "        serialization_format: cdr", "        offered_qos_profiles: \"%s\"" % QOS.replace("\n", "\\n"),
              "        type_description_hash: \"\"", "      message_count: %d" % counts[t]]
    y += ["  compression_format: \"%s\"" % ("zstd" if compress or compress_files else ""),
          "  compression_mode: \"%s\"" % ("MESSAGE" if compress else "FILE" if compress_files else ""),
          "  relative_file_paths:"]
    y += ["    - %s" % e[0] for e in entries]
    y += ["  files:"]
    for rel, a, b, n in entries:
        y += ["    - path: %s" % rel, "      starting_time:", "        nanoseconds_since_epoch: %d" % a,
              "      duration:", "        nanoseconds: %d" % (b - a), "      message_count: %d" % (n or 0)]
    y += ["  custom_data: ~", "  ros_distro: jazzy", ""]
    with open(os.path.join(outdir, "metadata.yaml"), "w") as f:
        f.write("\n".join(y))


if __name__ == "__main__":
    main(sys.argv[1:])
