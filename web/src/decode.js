// Decoders for advertised channels: CDR (XCDR1) against the channel's omgidl schema, and JSON.
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";

const text = new TextDecoder();

/**
 * A function DataView -> message for `channel`, or null when its encoding is not understood.
 * Throws when the schema does not parse.
 */
export function decoderFor(channel) {
  if (channel.encoding === "cdr" && channel.schemaEncoding === "omgidl") {
    const reader = new MessageReader(channel.schemaName, parseIDL(channel.schema));
    return (view) => reader.readMessage(view);
  }
  if (channel.encoding === "json") return (view) => JSON.parse(text.decode(view));
  return null;
}

/** Decoders by channel id, made once per channel; counts what failed to decode. */
export class Decoders {
  constructor() {
    this.byId = new Map();
    this.failures = 0;
  }

  clear() {
    this.byId.clear();
  }

  /** The decoded message, or undefined when it cannot be decoded. */
  decode(channel, view) {
    let d = this.byId.get(channel.id);
    if (d === undefined) {
      try {
        d = decoderFor(channel);
      } catch (e) {
        console.warn(`cohort: cannot read the schema of ${channel.topic}: ${e}`);
        d = null;
      }
      this.byId.set(channel.id, d);
    }
    if (!d) return undefined;
    try {
      return d(view);
    } catch (e) {
      this.failures++;
      return undefined;
    }
  }
}
