#!/bin/sh
# A throwaway PostgreSQL cluster for the tests and the benchmark, listening only on
# a Unix socket in its own temporary folder (no TCP port, so no clash with anything).
#   cluster.sh start STATE [extra postgres settings...]   prints the socket folder, also written to STATE
#   cluster.sh stop STATE                                 stops it and removes the folder
#   cluster.sh restart STATE
# Exit code 77 from start: no PostgreSQL server binaries here (the tests skip).
# As root the server runs as the 'postgres' user (initdb refuses root).
set -eu

command="$1"
state="$2"
shift 2

bin=""
for d in /usr/lib/postgresql/*/bin; do
  if [ -x "$d/initdb" ] && [ -x "$d/pg_ctl" ]; then bin="$d"; fi
done
if [ -z "$bin" ] && command -v pg_ctl >/dev/null 2>&1 && command -v initdb >/dev/null 2>&1; then
  bin="$(dirname "$(command -v pg_ctl)")"
fi

as_owner() {
  if [ "$(id -u)" -eq 0 ]; then
    runuser -u postgres -- "$@"
  else
    "$@"
  fi
}

case "$command" in
  start)
    if [ -z "$bin" ]; then
      echo "cluster.sh: no PostgreSQL server binaries (initdb, pg_ctl)" >&2
      exit 77
    fi
    if [ "$(id -u)" -eq 0 ] && ! id postgres >/dev/null 2>&1; then
      echo "cluster.sh: running as root and there is no 'postgres' user" >&2
      exit 77
    fi
    dir="$(mktemp -d /tmp/benchlog-pg.XXXXXX)"
    chmod 755 "$dir"
    if [ "$(id -u)" -eq 0 ]; then chown postgres "$dir"; fi
    user="$(id -un)"
    if [ "$(id -u)" -eq 0 ]; then user=postgres; fi
    as_owner "$bin/initdb" -D "$dir/data" -A trust -U "$user" -N -E UTF8 --locale=C >"$dir/initdb.log" 2>&1 || {
      cat "$dir/initdb.log" >&2
      rm -rf "$dir"
      exit 1
    }
    # Settings only a throwaway cluster may have (fsync off); the rest is default.
    # Commit timestamps give the tests the order in which concurrent merges committed.
    settings="-k $dir -c listen_addresses= -p 5432 -c fsync=off -c full_page_writes=off -c max_connections=60 -c track_commit_timestamp=on"
    for s in "$@"; do settings="$settings -c $s"; done
    as_owner "$bin/pg_ctl" -D "$dir/data" -l "$dir/server.log" -w -t 60 -o "$settings" start >/dev/null || {
      cat "$dir/server.log" >&2
      rm -rf "$dir"
      exit 1
    }
    printf '%s\n%s\n' "$dir" "$user" >"$state"
    echo "$dir"
    ;;
  stop)
    [ -f "$state" ] || exit 0
    dir="$(sed -n 1p "$state")"
    if [ -n "$dir" ] && [ -d "$dir/data" ]; then
      as_owner "$bin/pg_ctl" -D "$dir/data" -m immediate -w stop >/dev/null 2>&1 || true
    fi
    case "$dir" in /tmp/benchlog-pg.*) rm -rf "$dir" ;; esac
    rm -f "$state"
    ;;
  restart)
    dir="$(sed -n 1p "$state")"
    as_owner "$bin/pg_ctl" -D "$dir/data" -m fast -w restart >/dev/null
    ;;
  *)
    echo "usage: cluster.sh start|stop|restart STATE" >&2
    exit 2
    ;;
esac
