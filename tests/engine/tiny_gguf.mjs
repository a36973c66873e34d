// Writes a tiny llama-architecture GGUF (v3) model with random weights: one block, embedding 32, two heads, a
// character-level SPM vocabulary (<unk>, <s>, </s>, the 256 byte tokens, U+2581 and printable ASCII). It
// knows nothing; under a grammar it can only write what the grammar allows, which is what the test needs.
import { writeFileSync } from "node:fs";

const GGUF_UINT32 = 4, GGUF_INT32 = 5, GGUF_FLOAT32 = 6, GGUF_STRING = 8, GGUF_ARRAY = 9;
const GGML_F32 = 0;
const ALIGNMENT = 32;

class Writer {
  constructor() { this.chunks = []; this.size = 0; }
  push(buf) { this.chunks.push(buf); this.size += buf.length; }
  u32(v) { const b = Buffer.alloc(4); b.writeUInt32LE(v); this.push(b); }
  i32(v) { const b = Buffer.alloc(4); b.writeInt32LE(v); this.push(b); }
  u64(v) { const b = Buffer.alloc(8); b.writeBigUInt64LE(BigInt(v)); this.push(b); }
  f32(v) { const b = Buffer.alloc(4); b.writeFloatLE(v); this.push(b); }
  str(s) { const b = Buffer.from(s, "utf8"); this.u64(b.length); this.push(b); }
  pad() { const n = (ALIGNMENT - (this.size % ALIGNMENT)) % ALIGNMENT; if (n) this.push(Buffer.alloc(n)); }
  bytes() { return Buffer.concat(this.chunks); }
}

// A small deterministic generator (mulberry32), so the same seed writes the same model.
function random(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

export function writeTinyModel(path, { seed = 1, contextLength = 8192 } = {}) {
  const tokens = ["<unk>", "<s>", "</s>"];
  const types = [2, 3, 3];  // unknown, control, control
  for (let b = 0; b < 256; ++b) {
    tokens.push(`<0x${b.toString(16).toUpperCase().padStart(2, "0")}>`);
    types.push(6);  // byte
  }
  tokens.push("\u2581");
  types.push(1);
  for (let c = 0x21; c <= 0x7e; ++c) {
    tokens.push(String.fromCharCode(c));
    types.push(1);
  }
  const nVocab = tokens.length, nEmbd = 32, nHead = 2, nFf = 64;

  const metadata = [
    ["general.architecture", GGUF_STRING, "llama"],
    ["general.name", GGUF_STRING, "mend-tiny-random"],
    ["general.alignment", GGUF_UINT32, ALIGNMENT],
    ["llama.context_length", GGUF_UINT32, contextLength],
    ["llama.embedding_length", GGUF_UINT32, nEmbd],
    ["llama.block_count", GGUF_UINT32, 1],
    ["llama.feed_forward_length", GGUF_UINT32, nFf],
    ["llama.attention.head_count", GGUF_UINT32, nHead],
    ["llama.attention.head_count_kv", GGUF_UINT32, nHead],
    ["llama.rope.dimension_count", GGUF_UINT32, nEmbd / nHead],
    ["llama.attention.layer_norm_rms_epsilon", GGUF_FLOAT32, 1e-5],
    ["tokenizer.ggml.model", GGUF_STRING, "llama"],
    ["tokenizer.ggml.tokens", GGUF_ARRAY, [GGUF_STRING, tokens]],
    ["tokenizer.ggml.scores", GGUF_ARRAY, [GGUF_FLOAT32, tokens.map(() => 0)]],
    ["tokenizer.ggml.token_type", GGUF_ARRAY, [GGUF_INT32, types]],
    ["tokenizer.ggml.unknown_token_id", GGUF_UINT32, 0],
    ["tokenizer.ggml.bos_token_id", GGUF_UINT32, 1],
    ["tokenizer.ggml.eos_token_id", GGUF_UINT32, 2],
  ];
  const tensors = [
    ["token_embd.weight", [nEmbd, nVocab]],
    ["output_norm.weight", [nEmbd]],
    ["output.weight", [nEmbd, nVocab]],
    ["blk.0.attn_norm.weight", [nEmbd]],
    ["blk.0.attn_q.weight", [nEmbd, nEmbd]],
    ["blk.0.attn_k.weight", [nEmbd, nEmbd]],
    ["blk.0.attn_v.weight", [nEmbd, nEmbd]],
    ["blk.0.attn_output.weight", [nEmbd, nEmbd]],
    ["blk.0.ffn_norm.weight", [nEmbd]],
    ["blk.0.ffn_gate.weight", [nEmbd, nFf]],
    ["blk.0.ffn_down.weight", [nFf, nEmbd]],
    ["blk.0.ffn_up.weight", [nEmbd, nFf]],
  ];

  const w = new Writer();
  w.push(Buffer.from("GGUF", "ascii"));
  w.u32(3);
  w.u64(tensors.length);
  w.u64(metadata.length);
  const value = (type, v) => {
    if (type === GGUF_UINT32) w.u32(v);
    else if (type === GGUF_INT32) w.i32(v);
    else if (type === GGUF_FLOAT32) w.f32(v);
    else if (type === GGUF_STRING) w.str(v);
    else if (type === GGUF_ARRAY) {
      const [elementType, items] = v;
      w.u32(elementType);
      w.u64(items.length);
      for (const item of items) value(elementType, item);
    }
  };
  for (const [key, type, v] of metadata) {
    w.str(key);
    w.u32(type);
    value(type, v);
  }
  let offset = 0;
  const sizes = [];
  for (const [name, dims] of tensors) {
    w.str(name);
    w.u32(dims.length);
    for (const d of dims) w.u64(d);
    w.u32(GGML_F32);
    w.u64(offset);
    const bytes = dims.reduce((a, b) => a * b, 1) * 4;
    sizes.push(bytes);
    offset += Math.ceil(bytes / ALIGNMENT) * ALIGNMENT;
  }
  w.pad();
  const next = random(seed);
  tensors.forEach(([name], i) => {
    const data = Buffer.alloc(Math.ceil(sizes[i] / ALIGNMENT) * ALIGNMENT);
    const isNorm = name.endsWith("norm.weight");
    for (let k = 0; k < sizes[i] / 4; ++k) data.writeFloatLE(isNorm ? 1 : (next() - 0.5) * 0.5, k * 4);
    w.push(data);
  });
  writeFileSync(path, w.bytes());
  return { vocabulary: nVocab };
}
