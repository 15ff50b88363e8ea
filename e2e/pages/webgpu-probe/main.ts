// Reports whether a WebGPU adapter exists and proves the device runs work: it clears a texture on the
// GPU and reads it back (canvas presentation is not needed for that and is flaky on headless SwiftShader).
const GPU_BUFFER_USAGE = { MAP_READ: 0x0001, COPY_DST: 0x0008 };
const GPU_TEXTURE_USAGE = { COPY_SRC: 0x01, RENDER_ATTACHMENT: 0x10 };
const GPU_MAP_MODE_READ = 0x0001;

async function probe() {
  const gpu = navigator.gpu;
  if (!gpu) return { hasApi: false, adapter: false };
  const adapter = await gpu.requestAdapter();
  if (!adapter) return { hasApi: true, adapter: false };
  const device = await adapter.requestDevice();
  const texture = device.createTexture({
    size: [4, 4],
    format: 'rgba8unorm',
    usage: GPU_TEXTURE_USAGE.RENDER_ATTACHMENT | GPU_TEXTURE_USAGE.COPY_SRC,
  });
  // 256-byte row alignment is required for texture→buffer copies.
  const buffer = device.createBuffer({
    size: 256 * 4,
    usage: GPU_BUFFER_USAGE.MAP_READ | GPU_BUFFER_USAGE.COPY_DST,
  });
  const encoder = device.createCommandEncoder();
  const pass = encoder.beginRenderPass({
    colorAttachments: [
      {
        view: texture.createView(),
        clearValue: { r: 1, g: 0.5, b: 0, a: 1 },
        loadOp: 'clear',
        storeOp: 'store',
      },
    ],
  });
  pass.end();
  encoder.copyTextureToBuffer({ texture }, { buffer, bytesPerRow: 256 }, [4, 4]);
  device.queue.submit([encoder.finish()]);
  await buffer.mapAsync(GPU_MAP_MODE_READ);
  const firstPixel = Array.from(new Uint8Array(buffer.getMappedRange(0, 4)));
  buffer.unmap();
  return {
    hasApi: true,
    adapter: true,
    vendor: adapter.info.vendor,
    architecture: adapter.info.architecture,
    firstPixel,
  };
}

probe().then(
  (result) => Object.assign(window, { __webgpu: result, __ready: true }),
  (error: unknown) => Object.assign(window, { __webgpu: { error: String(error) }, __ready: true }),
);
