// turnpath's service worker: the app shell and the engine, cache-first, so the site opens
// offline after one visit and can be installed. Every URL is relative to this file, so it
// works under a sub-path. `make dist` writes the file list and the version (a hash of the
// files): a new build gets a new cache, and the old one is deleted when it takes over.
const VERSION = 'dev';
const SHELL = [/* SHELL */];
const CACHE = `turnpath-${VERSION}`;

self.addEventListener('install', (event) => {
  event.waitUntil(
    caches
      .open(CACHE)
      .then((cache) => cache.addAll(['./', ...SHELL]))
      .then(() => self.skipWaiting()),
  );
});

self.addEventListener('activate', (event) => {
  event.waitUntil(
    caches
      .keys()
      .then((keys) =>
        Promise.all(keys.filter((k) => k.startsWith('turnpath-') && k !== CACHE).map((k) => caches.delete(k))),
      )
      .then(() => self.clients.claim()),
  );
});

self.addEventListener('fetch', (event) => {
  const request = event.request;
  if (request.method !== 'GET' || new URL(request.url).origin !== self.location.origin) return;
  event.respondWith(
    caches.open(CACHE).then(async (cache) => {
      const hit = await cache.match(request, { ignoreSearch: true });
      if (hit) return hit;
      // Not in the shell (say, a file added after this build): from the network, kept.
      const response = await fetch(request);
      if (response.ok) cache.put(request, response.clone());
      return response;
    }),
  );
});
