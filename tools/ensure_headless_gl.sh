#!/usr/bin/env bash
# Headless MuJoCo rendering needs EGL (libegl1 + Mesa) or OSMesa. Install them with apt-get when
# neither is present and we may (root, apt-get available); otherwise say what is missing.
set -u
if ldconfig -p 2>/dev/null | grep -qE 'libEGL\.so\.1|libOSMesa\.so'; then
  exit 0
fi
if command -v apt-get >/dev/null 2>&1 && [ "$(id -u)" = "0" ]; then
  echo "installing headless OpenGL libraries (libegl1, libgl1-mesa-dri, libosmesa6)"
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libegl1 libgl1-mesa-dri libosmesa6 >/dev/null
  exit $?
fi
echo "warning: no EGL or OSMesa library found; video rendering will not work (apt-get install libegl1 libosmesa6)" >&2
exit 0
