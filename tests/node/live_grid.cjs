// node live_grid.cjs URL TOPIC: connect to a live instance with @foxglove/ws-protocol's client, subscribe to TOPIC,
// print "subscribed" once the subscription is sent, then the first message on it, decoded, as one JSON line; exit.
"use strict";
const { FoxgloveClient } = require("@foxglove/ws-protocol");
const WebSocket = require("ws");
const { decoderFor, summary } = require("./decode.cjs");

const [url, topic] = process.argv.slice(2);
const client = new FoxgloveClient({ ws: new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]) });
const decoders = new Map();
const timer = setTimeout(() => { console.error("no message within 60 s"); process.exit(1); }, 60000);
client.on("error", (e) => { console.error(String(e)); process.exit(1); });
client.on("advertise", (channels) => {
  for (const ch of channels) {
    if (ch.topic !== topic) continue;
    const schema = ch.schemaEncoding === "protobuf" ? Buffer.from(ch.schema, "base64") : Buffer.from(ch.schema);
    const id = client.subscribe(ch.id);
    decoders.set(id, decoderFor(ch.encoding, ch.schemaName, schema));
    process.stdout.write("subscribed\n");
  }
});
client.on("message", ({ subscriptionId, timestamp, data }) => {
  const decode = decoders.get(subscriptionId);
  if (!decode) return;
  const bytes = new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
  process.stdout.write(JSON.stringify({ topic, timestamp: timestamp.toString(), message: summary(topic, decode(bytes)) }) + "\n");
  clearTimeout(timer);
  client.close();
  process.exit(0);
});
