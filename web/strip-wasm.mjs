// Drops the custom sections (debug info, names, producers) of a WebAssembly module: section id 0.
// The code and data sections are copied byte for byte, so the module behaves the same.
export function stripCustomSections(bytes) {
  const head = bytes.subarray(0, 8);
  if (head[0] !== 0 || head[1] !== 0x61 || head[2] !== 0x73 || head[3] !== 0x6d) throw new Error("not a wasm module");
  const kept = [head];
  const dropped = {};
  let i = 8;
  while (i < bytes.length) {
    const start = i;
    const id = bytes[i++];
    let size = 0, shift = 0, b;
    do { b = bytes[i++]; size |= (b & 0x7f) << shift; shift += 7; } while (b & 0x80);
    const end = i + size;
    if (id === 0) {
      let n = 0; shift = 0; let j = i;
      do { b = bytes[j++]; n |= (b & 0x7f) << shift; shift += 7; } while (b & 0x80);
      const name = new TextDecoder().decode(bytes.subarray(j, j + n));
      dropped[name] = (dropped[name] || 0) + (end - start);
    } else {
      kept.push(bytes.subarray(start, end));
    }
    i = end;
  }
  const out = new Uint8Array(kept.reduce((s, p) => s + p.length, 0));
  let o = 0;
  for (const p of kept) { out.set(p, o); o += p.length; }
  return { bytes: out, dropped };
}
