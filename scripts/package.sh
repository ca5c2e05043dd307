#!/usr/bin/env bash
# Makes the installed product from the built jar (`./treps package` builds it first; docs/decisions/packaging.md):
#   target/package/treps_VERSION_amd64.deb          /opt/treps, /usr/bin/treps, desktop entry, icon, MIME types,
#                                                   man pages, bash and zsh completion; Depends: OSMesa, Mesa GL
#   target/package/treps-VERSION-linux-amd64.tar.gz the same application folder, for machines without dpkg
# jpackage (JDK 17) makes the application folder around a runtime jlinked with the modules jdeps finds; dpkg-deb
# packs the .deb so that every file it installs belongs to the package (dpkg -r takes all of them away).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
target="$here/target"
out="$target/package"
jar="$target/treps.jar"
[ -f "$jar" ] && [ -d "$target/lib" ] && [ -d "$target/shell/man" ] \
    || { echo "package: $jar, target/lib or target/shell is missing: build first (./treps package does)" >&2; exit 1; }

# the JDK 17 that builds: jpackage and jlink of the same release as the compiled classes
jdk="${TREPS_PACKAGE_JDK:-}"
if [ -z "$jdk" ]; then
    for j in "${JAVA_HOME:-}" /usr/lib/jvm/java-17-openjdk-amd64 /usr/lib/jvm/*17*; do
        [ -n "$j" ] && [ -x "$j/bin/jpackage" ] && grep -q '^JAVA_VERSION="17' "$j/release" 2>/dev/null && { jdk="$j"; break; }
    done
fi
[ -n "$jdk" ] || { echo "package: no JDK 17 with jpackage found (set TREPS_PACKAGE_JDK)" >&2; exit 1; }
for tool in dpkg-deb gzip tar; do command -v "$tool" >/dev/null || { echo "package: $tool is missing" >&2; exit 1; }; done

# the version from the jar's manifest (the one place it is kept), read with the JDK's own jar tool
manifest_dir="$(mktemp -d)"
(cd "$manifest_dir" && "$jdk/bin/jar" xf "$jar" META-INF/MANIFEST.MF)
version="$(tr -d '\r' <"$manifest_dir/META-INF/MANIFEST.MF" | sed -n 's/^Implementation-Version: //p')"
rm -rf "$manifest_dir"
[ -n "$version" ] || { echo "package: $jar has no Implementation-Version" >&2; exit 1; }
deb_version="${version/-SNAPSHOT/~SNAPSHOT}"   # a snapshot sorts before its release
app_version="${version%%-*}"                    # jpackage takes numbers only

rm -rf "$out/input" "$out/image" "$out/app" "$out/deb"
mkdir -p "$out/input"

# what the application finds beside its jar (org.treps.io.AppFolder): the samples and the docs
cp "$jar" "$out/input/"
cp -r "$target/lib" "$out/input/lib"
mkdir -p "$out/input/samples"
for s in README.md astronaut-strokes astronaut-dabs chelsea-strokes coffee-strokes photos; do cp -r "$here/samples/$s" "$out/input/samples/"; done
mkdir -p "$out/input/docs"
cp "$here"/docs/*.md "$out/input/docs/"
cp -r "$here/docs/images" "$out/input/docs/images"
cp "$here/NOTICE" "$here/README.md" "$out/input/"

# the runtime: the modules the jars use, kept while the jars and the JDK are the same
jars_sum="$( (ls -l "$target/lib"; cat "$jdk/release") | sha1sum | cut -d' ' -f1)"
if [ ! -x "$out/runtime/bin/java" ] || [ "$(cat "$out/runtime.key" 2>/dev/null)" != "$jars_sum" ]; then
    echo "package: finding modules (jdeps) and linking the runtime (jlink)..." >&2
    modules="$("$jdk/bin/jdeps" --ignore-missing-deps --print-module-deps --multi-release 17 -q \
        -cp "$target/lib/*" "$jar" "$target"/lib/*.jar 2>/dev/null | tail -1)"
    # jdk.zipfs: class-path resources read as a file system; jdk.crypto.ec: TLS, should a user's chain name a URL
    rm -rf "$out/runtime"
    "$jdk/bin/jlink" --add-modules "$modules,jdk.zipfs" --strip-debug --no-header-files --no-man-pages \
        --compress=2 --output "$out/runtime"
    echo "$jars_sum" >"$out/runtime.key"
fi

echo "package: jpackage app-image $app_version..." >&2
"$jdk/bin/jpackage" --type app-image --name TRePS --dest "$out/image" --input "$out/input" \
    --main-jar treps.jar --main-class org.treps.cli.Main --runtime-image "$out/runtime" \
    --app-version "$app_version" --icon "$here/packaging/treps.png" \
    --description "Thick Realistic Paint Surfaces" --vendor "TRePS" \
    --java-options '-XX:MaxRAMPercentage=50 --add-exports java.base/java.lang=ALL-UNNAMED --add-exports java.desktop/sun.awt=ALL-UNNAMED --add-exports java.desktop/sun.java2d=ALL-UNNAMED --add-opens java.desktop/sun.awt=ALL-UNNAMED --add-opens java.desktop/sun.java2d=ALL-UNNAMED --add-opens java.desktop/java.awt=ALL-UNNAMED'
mv "$out/image/TRePS" "$out/app"
app="$out/app"
# bin/TRePS is jpackage's native launcher (the window, or a command); bin/treps the wrapper with the launcher's JVM settings
install -m 755 "$here/packaging/treps-wrapper.sh" "$app/bin/treps"
share="$app/share"
install -D -m 644 "$target/shell/bash/treps" "$share/bash-completion/completions/treps"
install -D -m 644 "$target/shell/zsh/_treps" "$share/zsh/vendor-completions/_treps"
mkdir -p "$share/man/man1"
for page in "$target"/shell/man/man1/*.1; do gzip -9 -n -c "$page" >"$share/man/man1/$(basename "$page").gz"; done
install -D -m 644 "$here/packaging/treps.desktop" "$share/applications/treps.desktop"
install -D -m 644 "$here/packaging/treps.png" "$share/icons/hicolor/256x256/apps/treps.png"
install -D -m 644 "$here/packaging/treps-mime.xml" "$share/mime/packages/treps.xml"

echo "package: the app-image tar.gz..." >&2
tarball="$out/treps-$version-linux-amd64.tar.gz"
rm -f "$tarball"
(cd "$out" && mv app treps && tar -czf "$tarball" treps && mv treps app)

echo "package: the .deb..." >&2
deb="$out/deb"
mkdir -p "$deb/opt" "$deb/usr/bin" "$deb/DEBIAN"
cp -al "$app" "$deb/opt/treps"                       # hard links: no second copy of the runtime
ln -s ../../opt/treps/bin/treps "$deb/usr/bin/treps"
cp -al "$app/share" "$deb/usr/share"                 # where man, bash-completion, zsh, the menu and MIME look
cat >"$deb/DEBIAN/control" <<CONTROL
Package: treps
Version: $deb_version
Architecture: amd64
Maintainer: TRePS <treps@localhost>
Installed-Size: $(du -sk "$deb/opt" | cut -f1)
Depends: libosmesa6, libgl1-mesa-dri, libgl1, libc6, libstdc++6, zlib1g, libx11-6, libxext6, libxi6, libxrender1, libxtst6, libasound2, libfreetype6, libfontconfig1, fonts-dejavu-core | fonts-freefont-ttf, libharfbuzz0b, libjpeg62-turbo, libgif7, liblcms2-2, libpng16-16
Section: graphics
Priority: optional
Homepage: https://github.com/treps/treps
Description: Thick Realistic Paint Surfaces
 Builds impasto height and normal maps from stroke paintings and shows them
 lit in 3D: a designer window, a gallery kiosk with head tracking, and a
 command line (treps build, render, mesh, rti, ...). Carries its own Java
 runtime; OSMesa renders without a display.
CONTROL
deb_file="$out/treps_${deb_version}_amd64.deb"
rm -f "$deb_file"
dpkg-deb --root-owner-group -Zgzip -z6 --build "$deb" "$deb_file" >/dev/null
rm -rf "$deb" "$out/image" "$out/input"
echo "$deb_file"
echo "$tarball"
