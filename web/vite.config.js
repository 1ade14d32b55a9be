// Vite build of the dashboard: relative asset paths so the C++ server serves build/web as is.
import { defineConfig } from 'vite';

export default defineConfig({
  base: './',
  build: {
    outDir: process.env.BIOAWARE_WEB_OUT || '../build/web',
    emptyOutDir: true,
    chunkSizeWarningLimit: 1200,
  },
});
