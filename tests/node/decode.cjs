// Decoding shared by the two checks: a schema (protobuf FileDescriptorSet or JSON) -> a decoder of its messages.
"use strict";
const protobuf = require("protobufjs");
const descriptor = require("protobufjs/ext/descriptor");

function decoderFor(encoding, schemaName, schemaData) {
  if (encoding === "json") {
    const text = new TextDecoder();
    return (data) => JSON.parse(text.decode(data));
  }
  const root = protobuf.Root.fromDescriptor(descriptor.FileDescriptorSet.decode(schemaData));
  const type = root.lookupType(schemaName);
  return (data) => type.toObject(type.decode(data), { longs: Number, defaults: true });
}

// What the Python test compares: the grid's dimensions and fields, each field's bytes in the grid's own order.
function summary(topic, msg) {
  if (msg.cellStride !== undefined && msg.fields !== undefined && msg.data !== undefined) {
    const data = Buffer.from(msg.data);
    const n = data.length / msg.cellStride;
    const fields = {};
    for (const f of msg.fields) {
      const out = Buffer.alloc(n);
      for (let i = 0; i < n; i++) out[i] = data[i * msg.cellStride + f.offset];
      fields[f.name] = out.toString("base64");
    }
    return { columns: msg.columnCount, rows: msg.rowCount, frame: msg.frameId, fields };
  }
  if (msg.data instanceof Uint8Array) {
    return { frame: msg.frameId, format: msg.format, bytes: msg.data.length, data: Buffer.from(msg.data).toString("base64") };
  }
  return msg;
}

module.exports = { decoderFor, summary };
