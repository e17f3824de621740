"""A real chat-completions HTTP server on 127.0.0.1 with scripted answers, for the agent tests.

``ChatServer(script)`` serves ``POST /v1/chat/completions``; ``script(role, body, count)``
returns a ``Reply`` (status, content, delay, headers), where ``role`` is recognised from the
system prompt, ``body`` is the parsed request and ``count`` how many requests that role had
before this one. Every request is kept in ``server.requests`` (role, headers, body, and the
``start`` and ``end`` of its answer on the monotonic clock); :meth:`ChatServer.round_trips`
counts the longest chain of requests each sent after the previous one was answered.
"""

from __future__ import annotations

import json
import threading
import time
from collections import defaultdict
from collections.abc import Callable
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

from harmon.agents.prompts import PROMPT_DIR

ROLE_MARKERS = {
    role: (PROMPT_DIR / f"{role}.txt").read_text()[:60]
    for role in ("split", "head", "fingers", "classify", "judge", "adjust", "plan")
}


@dataclass
class Reply:
    content: str | None = None  # the assistant message; None with a non-200 status
    status: int = 200
    delay: float = 0.0  # [s] wait before answering (to trigger client timeouts)
    headers: dict[str, str] = field(default_factory=dict)
    raw: str | None = None  # a body sent as is instead of a completion


def role_of(body: dict) -> str:
    system = next((m for m in body.get("messages", []) if m.get("role") == "system"), None)
    text = system["content"] if system and isinstance(system["content"], str) else ""
    for role, marker in ROLE_MARKERS.items():
        if text.startswith(marker):
            return role
    return "unknown"


def completion(content: str, model: str) -> dict:
    return {
        "id": "chatcmpl-test",
        "object": "chat.completion",
        "created": int(time.time()),
        "model": model,
        "choices": [{"index": 0, "message": {"role": "assistant", "content": content}, "finish_reason": "stop"}],
        "usage": {"prompt_tokens": 1, "completion_tokens": 1, "total_tokens": 2},
    }


class ChatServer:
    def __init__(self, script: Callable[[str, dict, int], Reply]) -> None:
        self.script = script
        self.requests: list[dict] = []
        self.counts: dict[str, int] = defaultdict(int)
        self.in_flight = 0
        self.max_in_flight = 0  # most requests being answered at the same time
        self._lock = threading.Lock()
        server = self

        class Handler(BaseHTTPRequestHandler):
            def log_message(self, *args) -> None:  # keep test output quiet
                pass

            def do_POST(self) -> None:
                length = int(self.headers.get("content-length", 0))
                body = json.loads(self.rfile.read(length) or b"{}")
                role = role_of(body)
                record = {
                    "role": role,
                    "headers": {k.lower(): v for k, v in self.headers.items()},
                    "body": body,
                    "start": time.monotonic(),
                }
                with server._lock:
                    count = server.counts[role]
                    server.counts[role] += 1
                    server.requests.append(record)
                    server.in_flight += 1
                    server.max_in_flight = max(server.max_in_flight, server.in_flight)
                reply = server.script(role, body, count)
                if reply.delay:
                    time.sleep(reply.delay)
                with server._lock:
                    server.in_flight -= 1
                    record["end"] = time.monotonic()
                if reply.raw is not None:
                    payload = reply.raw.encode()
                elif reply.status == 200:
                    payload = json.dumps(completion(reply.content or "", body.get("model", ""))).encode()
                else:
                    payload = json.dumps({"error": {"message": f"scripted {reply.status}", "type": "test"}}).encode()
                try:
                    self.send_response(reply.status)
                    self.send_header("content-type", "application/json")
                    self.send_header("content-length", str(len(payload)))
                    for k, v in reply.headers.items():
                        self.send_header(k, v)
                    self.end_headers()
                    self.wfile.write(payload)
                except (BrokenPipeError, ConnectionResetError):
                    pass  # the client gave up (a timeout test)

        self.httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.httpd.daemon_threads = True
        self.thread = threading.Thread(target=self.httpd.serve_forever, kwargs={"poll_interval": 0.02}, daemon=True)

    @property
    def base_url(self) -> str:
        host, port = self.httpd.server_address[:2]
        return f"http://{host}:{port}/v1"

    def roles(self) -> list[str]:
        return [r["role"] for r in self.requests]

    def round_trips(self) -> int:
        """The longest chain of requests in which each was sent after the one before was answered."""
        done = sorted((r for r in self.requests if "end" in r), key=lambda r: r["start"])
        depth: list[int] = []
        for i, r in enumerate(done):
            before = [depth[j] for j in range(i) if done[j]["end"] <= r["start"]]
            depth.append(1 + max(before, default=0))
        return max(depth, default=0)

    def __enter__(self) -> ChatServer:
        self.thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self.httpd.shutdown()
        self.httpd.server_close()
