# Sourced by the fetch tests: serves a folder whose subjects/ links to the
# shared CMU data (CMU's own layout) with Python's http.server on 127.0.0.1.
# start_local_cmu_site DATA_DIR WORK_DIR sets `port` and `server` (killed on exit).
start_local_cmu_site() {
  local data=$1 work=$2
  rm -rf "$work" && mkdir -p "$work/site"
  ln -s "$data/cmu" "$work/site/subjects"
  port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
  (cd "$work/site" && exec python3 -m http.server "$port" --bind 127.0.0.1) >"$work/server.log" 2>&1 &
  server=$!
  trap 'kill $server 2>/dev/null || true' EXIT
  for _ in $(seq 100); do (echo > "/dev/tcp/127.0.0.1/$port") 2>/dev/null && return 0; sleep 0.1; done
  echo "FAIL: the local HTTP server did not start"; return 1
}
