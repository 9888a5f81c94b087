// node read_mcap.cjs FILE: every message of an MCAP recording, decoded by the stock reader (@mcap/core, zstd by
// fzstd, protobuf by protobufjs from the file's own schemas), printed as JSON lines {topic, schema, logTime, message}.
"use strict";
const fs = require("fs");
const { McapStreamReader } = require("@mcap/core");
const fzstd = require("fzstd");
const { decoderFor, summary } = require("./decode.cjs");

const reader = new McapStreamReader({
  decompressHandlers: { zstd: (data, size) => fzstd.decompress(data, new Uint8Array(Number(size))) },
});
reader.append(fs.readFileSync(process.argv[2]));
const schemas = new Map();
const channels = new Map();
let record;
while ((record = reader.nextRecord()) !== undefined) {
  if (record.type === "Schema") schemas.set(record.id, record);
  else if (record.type === "Channel") {
    const s = schemas.get(record.schemaId);
    channels.set(record.id, { topic: record.topic, schema: s.name, decode: decoderFor(record.messageEncoding, s.name, s.data) });
  } else if (record.type === "Message") {
    const c = channels.get(record.channelId);
    const line = { topic: c.topic, schema: c.schema, logTime: record.logTime.toString(), message: summary(c.topic, c.decode(record.data)) };
    process.stdout.write(JSON.stringify(line) + "\n");
  }
}
if (!reader.done()) {
  console.error("the recording ended before its footer");
  process.exit(1);
}
