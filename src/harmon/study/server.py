"""``harmon study serve``: the rating page and its JSON API, on the standard library's HTTP server.

Routes (everything else is 404; the answers and mode names are never served):

- ``GET /``: the rating page; ``GET /study.js``, ``GET /study.css``: its script and style;
- ``GET /api/study?rater=NAME``: the aspects and every item (id, description, clips in an order
  shuffled for that rater, each with a letter and a video URL; no mode names);
- ``GET /media/TOKEN.mp4``: a clip's video (byte ranges supported, for seeking);
- ``POST /api/raters``: ``{"rater": NAME}`` claims a new rater name; the reply ``{"rater", "token"}``
  holds the token every answer of that rater must carry (409 when the name is taken);
- ``POST /api/answers``: one answer, JSON ``{"rater", "item", "scores": {CLIP: {"head_fingers",
  "arms", "body"}}, "best": [CLIP, ...]}`` (at most ``MAX_BODY`` bytes) with the header
  ``Authorization: Bearer TOKEN`` of that rater (401 without, 403 with another's); stored before
  the reply, which is ``{"stored": true, "progress": ...}``;
- ``GET /api/progress?rater=NAME``: ``{"rater", "answered", "items", "remaining": [ids]}``;
  without ``rater``: ``{"items", "answers", "raters": {name: answered}}``.

A bad request gets ``{"error": "..."}`` with 400, 401, 403, 404, 405, 409, 411, 413, 414, 415 or
416, and the server goes on. A video is served only from inside the study folder.
"""

from __future__ import annotations

import contextlib
import json
import logging
import random
import re
import threading
from http import HTTPStatus
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from importlib import resources
from pathlib import Path
from typing import Any
from urllib.parse import parse_qs, urlsplit

from pydantic import ValidationError

from harmon.errors import InputError
from harmon.study.raters import NameTaken, RaterTokens
from harmon.study.spec import ANSWERS_FILE, ASPECTS, MAX_RATER, Answer, Join, Study, load_study
from harmon.study.store import AnswerStore

log = logging.getLogger(__name__)

MAX_BODY = 16 * 1024  # [bytes] largest accepted answer
MAX_URL = 2048  # [characters]
MAX_FIELDS = 10  # query fields in a URL
TIMEOUT = 15.0  # [s] a client that sends nothing for this long is dropped
MEDIA = re.compile(r"^/media/([0-9a-f]{12})\.mp4$")
STATIC = {
    "/": ("index.html", "text/html; charset=utf-8"),
    "/study.js": ("study.js", "text/javascript"),
    "/study.css": ("study.css", "text/css"),
}
CSP = "default-src 'self'; script-src 'self'; style-src 'self'; media-src 'self'; img-src 'self' data:; object-src 'none'; frame-ancestors 'none'"
LETTERS = "ABCDEFGHIJKLMNOPQRSTUVWXYZ"


class BadRequest(Exception):
    def __init__(self, status: HTTPStatus, message: str) -> None:
        super().__init__(message)
        self.status = status


class StudyApp:
    """The state behind the handlers: the study, its folder, its answers."""

    def __init__(self, folder: Path | str) -> None:
        self.folder = Path(folder).resolve()
        self.study: Study = load_study(self.folder)
        self.store = AnswerStore(self.folder / ANSWERS_FILE)
        self.raters = RaterTokens(self.folder)
        self.videos = {c.clip: self._inside(c.video) for item in self.study.items for c in item.clips}
        missing = [str(p) for p in self.videos.values() if not p.is_file()]
        if missing:
            raise InputError(missing[0], "a video of the study is missing; make the study again")
        self.static = {
            route: resources.files("harmon.study").joinpath("web", name).read_bytes()
            for route, (name, _) in STATIC.items()
        }

    def _inside(self, relative: str) -> Path:
        """A file of the study folder (a link pointing out of it is refused)."""
        path = (self.folder / relative).resolve()
        if not path.is_relative_to(self.folder):
            raise InputError(str(self.folder / relative), "a study video must lie inside the study folder")
        return path

    def items_for(self, rater: str) -> dict[str, Any]:
        items = []
        for item in self.study.items:
            clips = list(item.clips)
            random.Random(f"{self.study.seed}|{rater}|{item.id}").shuffle(clips)
            items.append(
                {
                    "id": item.id,
                    "text": item.text,
                    "clips": [
                        {"clip": c.clip, "label": LETTERS[k % 26], "video": f"/media/{c.clip}.mp4"}
                        for k, c in enumerate(clips)
                    ],
                }
            )
        return {"aspects": [{"key": k, "label": label} for k, label in ASPECTS], "items": items}

    def progress(self, rater: str | None) -> dict[str, Any]:
        latest = self.store.latest()
        ids = [i.id for i in self.study.items]
        if rater is None:
            counts: dict[str, int] = {}
            for r, _ in latest:
                counts[r] = counts.get(r, 0) + 1
            return {"items": len(ids), "answers": len(latest), "raters": counts}
        done = {item for r, item in latest if r == rater}
        return {
            "rater": rater,
            "answered": len(done),
            "items": len(ids),
            "remaining": [i for i in ids if i not in done],
        }

    def join(self, raw: bytes) -> dict[str, Any]:
        joined = _parsed(Join, raw, "rater")
        try:
            token = self.raters.join(joined.rater)
        except NameTaken:
            raise BadRequest(
                HTTPStatus.CONFLICT, "this rater name is taken: choose another, or continue in the browser you began in"
            ) from None
        return {"rater": joined.rater, "token": token}

    def answer(self, raw: bytes, token: str | None) -> dict[str, Any]:
        answer = _parsed(Answer, raw, "answer")
        if token is None:
            raise BadRequest(HTTPStatus.UNAUTHORIZED, "send the rater's token: Authorization: Bearer TOKEN")
        if not self.raters.holds(answer.rater, token):
            raise BadRequest(HTTPStatus.FORBIDDEN, "this token does not belong to that rater")
        item = self.study.item(answer.item)
        if item is None:
            raise BadRequest(HTTPStatus.BAD_REQUEST, "item: no such item in this study")
        try:
            answer.check_against(item)
        except ValueError as exc:
            raise BadRequest(HTTPStatus.BAD_REQUEST, str(exc)) from None
        self.store.append(answer)
        return {"stored": True, "progress": self.progress(answer.rater)}


def _parsed(model: Any, raw: bytes, what: str) -> Any:
    """``raw`` JSON validated as ``model``; a :class:`BadRequest` naming the first problem."""
    try:
        body = json.loads(raw.decode("utf-8"))
    except (UnicodeDecodeError, ValueError):
        raise BadRequest(HTTPStatus.BAD_REQUEST, "the body is not JSON") from None
    try:
        return model.model_validate(body)
    except ValidationError as exc:
        err = exc.errors()[0]
        where = ".".join(str(x) for x in err.get("loc", ())) or what
        raise BadRequest(HTTPStatus.BAD_REQUEST, f"{where}: {err.get('msg', 'invalid')}") from None


def _query(text: str) -> dict[str, list[str]]:
    try:
        return parse_qs(text, max_num_fields=MAX_FIELDS)
    except ValueError:
        raise BadRequest(HTTPStatus.BAD_REQUEST, f"at most {MAX_FIELDS} query fields") from None


def _bearer(value: str | None) -> str | None:
    scheme, _, token = (value or "").strip().partition(" ")
    return token.strip() if scheme.lower() == "bearer" and token.strip() else None


def _rater(query: dict[str, list[str]]) -> str | None:
    values = query.get("rater")
    if not values:
        return None
    rater = values[0].strip()
    if not rater or len(rater) > MAX_RATER or not rater.isprintable():
        raise BadRequest(HTTPStatus.BAD_REQUEST, f"rater: 1 to {MAX_RATER} printable characters")
    return rater


class StudyHandler(BaseHTTPRequestHandler):
    server_version = "harmon-study"
    protocol_version = "HTTP/1.1"
    app: StudyApp  # set on the subclass made by make_server

    def setup(self) -> None:
        super().setup()
        self.connection.settimeout(TIMEOUT)

    def log_message(self, format: str, *args: Any) -> None:  # the library logs, never prints
        log.info("%s %s", self.address_string(), format % args)

    # ---- replies ------------------------------------------------------------------------------
    def _headers(self, status: HTTPStatus, ctype: str, length: int, extra: dict[str, str] | None = None) -> None:
        self.send_response(status)
        self.send_header("Content-Type", ctype)
        self.send_header("Content-Length", str(length))
        self.send_header("X-Content-Type-Options", "nosniff")
        self.send_header("Content-Security-Policy", CSP)
        self.send_header("Cache-Control", "no-store")
        self.send_header("Referrer-Policy", "no-referrer")
        for key, value in (extra or {}).items():
            self.send_header(key, value)
        self.end_headers()

    def _json(self, status: HTTPStatus, value: Any) -> None:
        body = json.dumps(value, ensure_ascii=False).encode("utf-8")
        self._headers(status, "application/json; charset=utf-8", len(body))
        if self.command != "HEAD":
            self.wfile.write(body)

    def _error(self, status: HTTPStatus, message: str) -> None:
        self._json(status, {"error": message})

    def send_error(self, code: int, message: str | None = None, explain: str | None = None) -> None:
        # malformed request lines and headers end here too: a JSON error, then close
        self.close_connection = True
        with contextlib.suppress(OSError):  # the client went away
            self._error(HTTPStatus(code), message or HTTPStatus(code).phrase)

    # ---- routes -------------------------------------------------------------------------------
    def _route(self) -> None:
        if len(self.path) > MAX_URL:
            raise BadRequest(HTTPStatus.REQUEST_URI_TOO_LONG, "URL too long")
        url = urlsplit(self.path)
        query = _query(url.query)
        if self.command in ("GET", "HEAD"):
            if url.path in STATIC:
                body = self.app.static[url.path]
                self._headers(HTTPStatus.OK, STATIC[url.path][1], len(body))
                if self.command == "GET":
                    self.wfile.write(body)
                return
            if url.path == "/api/study":
                rater = _rater(query)
                if rater is None:
                    raise BadRequest(HTTPStatus.BAD_REQUEST, "rater: give ?rater=NAME")
                return self._json(HTTPStatus.OK, self.app.items_for(rater))
            if url.path == "/api/progress":
                return self._json(HTTPStatus.OK, self.app.progress(_rater(query)))
            match = MEDIA.match(url.path)
            if match and match.group(1) in self.app.videos:
                return self._video(self.app.videos[match.group(1)])
            raise BadRequest(HTTPStatus.NOT_FOUND, "no such page")
        if self.command == "POST":
            if url.path == "/api/raters":
                return self._json(HTTPStatus.OK, self.app.join(self._body()))
            if url.path != "/api/answers":
                raise BadRequest(HTTPStatus.NOT_FOUND, "no such endpoint")
            token = _bearer(self.headers.get("Authorization"))
            return self._json(HTTPStatus.OK, self.app.answer(self._body(), token))
        raise BadRequest(HTTPStatus.METHOD_NOT_ALLOWED, f"{self.command} is not supported")

    def _body(self) -> bytes:
        ctype = self.headers.get("Content-Type", "").split(";")[0].strip().lower()
        if ctype != "application/json":
            raise BadRequest(HTTPStatus.UNSUPPORTED_MEDIA_TYPE, "send the answer as application/json")
        if self.headers.get("Transfer-Encoding"):
            raise BadRequest(HTTPStatus.LENGTH_REQUIRED, "send a Content-Length, not a chunked body")
        try:
            length = int(self.headers.get("Content-Length", ""))
        except ValueError:
            raise BadRequest(HTTPStatus.LENGTH_REQUIRED, "Content-Length missing or not a number") from None
        if length < 0:
            raise BadRequest(HTTPStatus.BAD_REQUEST, "negative Content-Length")
        if length > MAX_BODY:
            raise BadRequest(HTTPStatus.REQUEST_ENTITY_TOO_LARGE, f"an answer is at most {MAX_BODY} bytes")
        body = self.rfile.read(length)
        if len(body) != length:
            raise BadRequest(HTTPStatus.BAD_REQUEST, "the body is shorter than its Content-Length")
        return body

    def _video(self, path: Path) -> None:
        size = path.stat().st_size
        start, end, status = 0, size - 1, HTTPStatus.OK
        ranged = self.headers.get("Range", "")
        match = re.fullmatch(r"bytes=(\d*)-(\d*)", ranged.strip()) if ranged else None
        if ranged and (match is None or not (match.group(1) or match.group(2))):
            raise BadRequest(HTTPStatus.REQUESTED_RANGE_NOT_SATISFIABLE, "unsupported Range")
        if match:
            if match.group(1):
                start = int(match.group(1))
                end = min(int(match.group(2)), size - 1) if match.group(2) else size - 1
            else:
                start = max(0, size - int(match.group(2)))
            if start > end or start >= size:
                raise BadRequest(HTTPStatus.REQUESTED_RANGE_NOT_SATISFIABLE, "Range outside the file")
            status = HTTPStatus.PARTIAL_CONTENT
        extra = {"Accept-Ranges": "bytes"}
        if status == HTTPStatus.PARTIAL_CONTENT:
            extra["Content-Range"] = f"bytes {start}-{end}/{size}"
        self._headers(status, "video/mp4", end - start + 1, extra)
        if self.command == "HEAD":
            return
        with open(path, "rb") as f:
            f.seek(start)
            left = end - start + 1
            while left > 0:
                chunk = f.read(min(left, 1 << 16))
                if not chunk:
                    break
                self.wfile.write(chunk)
                left -= len(chunk)

    def _handle(self) -> None:
        try:
            self._route()
        except BadRequest as exc:
            if exc.status >= 400 and self.command == "POST":
                self.close_connection = True  # an unread body must not be taken for the next request
            self._error(exc.status, str(exc))
        except (BrokenPipeError, ConnectionResetError, TimeoutError):
            self.close_connection = True
        except Exception:  # a bug must not stop the study
            log.exception("error answering %s %s", self.command, self.path)
            self.close_connection = True
            self._error(HTTPStatus.INTERNAL_SERVER_ERROR, "internal error")

    do_GET = do_HEAD = do_POST = do_PUT = do_DELETE = do_PATCH = do_OPTIONS = _handle


class StudyServer(ThreadingHTTPServer):
    daemon_threads = True
    allow_reuse_address = True


def make_server(folder: Path | str, host: str = "127.0.0.1", port: int = 8000) -> StudyServer:
    """A server for the study in ``folder`` (not yet serving: call ``serve_forever``)."""
    app = StudyApp(folder)
    handler = type("BoundStudyHandler", (StudyHandler,), {"app": app})
    try:
        return StudyServer((host, port), handler)
    except OSError as exc:
        raise InputError(f"{host}:{port}", f"cannot listen there ({exc.strerror or exc})") from None


def serve_in_thread(server: StudyServer) -> threading.Thread:
    thread = threading.Thread(target=server.serve_forever, args=(0.05,), name="harmon-study", daemon=True)
    thread.start()
    return thread
