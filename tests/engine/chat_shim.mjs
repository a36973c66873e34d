// A small Chat Completions server on 127.0.0.1 in front of a real llama.cpp (node-llama-cpp, CPU build shipped
// in the npm package). It first writes a tiny random-weight model to the path given as the first argument
// (tiny_gguf.mjs); then POST /v1/chat/completions with a GBNF `grammar` field samples one answer under that
// grammar, and answers as llama-server would. Usage counts are
// the engine's own tokens (the whole prompt is tokenized for prompt_tokens; the tiny model sees only its tail,
// since it has nothing to learn from the rest). Prints "listening PORT" when ready; stops on SIGTERM or when
// standard input closes.
import { getLlama, LlamaCompletion } from "node-llama-cpp";
import { createServer } from "node:http";
import { writeTinyModel } from "./tiny_gguf.mjs";

const [modelPath] = process.argv.slice(2);
writeTinyModel(modelPath, { seed: 7 });
const llama = await getLlama({ gpu: false, build: "never", logLevel: "error" });
const model = await llama.loadModel({ modelPath });
const context = await model.createContext({ contextSize: 8192, threads: 1, batchSize: 64 });
const sequence = context.getSequence();
const completion = new LlamaCompletion({ contextSequence: sequence });
const PROMPT_TAIL = 128;

function send(res, status, body) {
  res.writeHead(status, { "content-type": "application/json" });
  res.end(JSON.stringify(body));
}

let busy = Promise.resolve();  // one generation at a time on the one sequence
async function answer(request) {
  if (typeof request.grammar !== "string" || request.grammar.length === 0)
    return [400, { error: { message: "this test server samples only under a GBNF grammar", type: "invalid_request_error" } }];
  const prompt = (request.messages ?? []).map((m) => `${m.role}: ${m.content}`).join("\n");
  const promptTokens = model.tokenize(prompt);
  const grammar = await llama.createGrammar({ grammar: request.grammar });
  const maxTokens = Number.isInteger(request.max_tokens) ? request.max_tokens : 6000;
  await sequence.clearHistory();
  const { response, metadata } = await completion.generateCompletionWithMeta(promptTokens.slice(-PROMPT_TAIL), {
    grammar,
    maxTokens,
    seed: Number.isInteger(request.seed) ? request.seed : 1,
    temperature: typeof request.temperature === "number" && request.temperature > 0 ? request.temperature : 0.8,
  });
  const completionTokens = model.tokenize(response).length;
  return [200, {
    id: "chatcmpl-engine",
    object: "chat.completion",
    created: Math.floor(Date.now() / 1000),
    model: request.model ?? "tiny",
    choices: [{ index: 0, message: { role: "assistant", content: response },
                finish_reason: metadata.stopReason === "maxTokens" ? "length" : "stop" }],
    usage: { prompt_tokens: promptTokens.length, completion_tokens: completionTokens,
             total_tokens: promptTokens.length + completionTokens },
  }];
}

const server = createServer((req, res) => {
  if (req.method !== "POST" || req.url !== "/v1/chat/completions")
    return send(res, 404, { error: { message: "not found", type: "not_found_error" } });
  let body = "";
  req.on("data", (chunk) => (body += chunk));
  req.on("end", () => {
    busy = busy.then(async () => {
      try {
        const [status, reply] = await answer(JSON.parse(body));
        send(res, status, reply);
      } catch (error) {
        send(res, 500, { error: { message: String(error?.message ?? error), type: "server_error" } });
      }
    });
  });
});
server.listen(0, "127.0.0.1", () => console.log(`listening ${server.address().port}`));
const stop = () => { server.close(); process.exit(0); };
process.on("SIGTERM", stop);
process.stdin.on("end", stop);
process.stdin.resume();
