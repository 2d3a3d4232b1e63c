import { defineConfig } from "vite";

// The bundle is built into the Python package, so `pip install gustlab` needs no Node.
export default defineConfig({
  base: "./",
  build: {
    outDir: "../python/gustlab/server/static",
    emptyOutDir: true,
    chunkSizeWarningLimit: 1200,
  },
});
