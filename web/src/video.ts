/**
 * Video export of the image morph (issue #21): the warped frames encoded by the browser's
 * WebCodecs into a WebM file, in the worker. mediabunny does the encoding and the muxing: it
 * is a maintained, dependency-free TypeScript media toolkit whose WebM writer and WebCodecs
 * plumbing (encoder configuration, back-pressure, timestamps) we would otherwise write
 * ourselves; only its WebM output is imported, so the rest is tree-shaken away.
 */

import {
  BufferTarget,
  CanvasSource,
  Output,
  QUALITY_HIGH,
  WebMOutputFormat,
  canEncodeVideo,
  type VideoCodec,
} from 'mediabunny';
import { canvas2d } from './codec';

/** A video being written, one frame after another. */
export interface VideoTrack {
  /** Adds the next frame (RGBA, the size the video began with), shown for `seconds`. */
  add(rgba: Uint8ClampedArray<ArrayBuffer>, seconds: number): Promise<void>;
  /** Ends the video: the whole file. */
  finish(): Promise<Uint8Array<ArrayBuffer>>;
  /** Drops the video and what of it was encoded. */
  cancel(): Promise<void>;
}

/** Begins videos of `width` × `height`; the worker's is {@link webmWriter}, tests give their own. */
export type VideoWriter = (width: number, height: number) => Promise<VideoTrack>;

/** The codecs tried, in order: VP9, then VP8 (both in every Chromium build, unlike H.264). */
const CODECS: readonly VideoCodec[] = ['vp9', 'vp8'];

/**
 * A WebM writer over WebCodecs, or a refusal that says what is missing. VP8 and VP9 take even
 * sizes only in some encoders, so an odd width or height is padded by one pixel of the
 * frame's own edge.
 */
export const webmWriter: VideoWriter = async (width, height) => {
  if (typeof OffscreenCanvas === 'undefined' || typeof VideoEncoder === 'undefined') {
    throw new Error(
      'this browser cannot encode video (it lacks WebCodecs); export the images as a GIF instead',
    );
  }
  const [w, h] = [width + (width % 2), height + (height % 2)];
  let codec: VideoCodec | undefined;
  for (const c of CODECS) {
    if (await canEncodeVideo(c, { width: w, height: h, quality: QUALITY_HIGH })) {
      codec = c;
      break;
    }
  }
  if (codec === undefined) {
    throw new Error(
      `this browser cannot encode VP9 or VP8 video at ${w}×${h}; export the images as a GIF instead`,
    );
  }
  const context = canvas2d(w, h);
  const canvas = context.canvas;
  const target = new BufferTarget();
  const output = new Output({ format: new WebMOutputFormat(), target });
  const source = new CanvasSource(canvas, { codec, quality: QUALITY_HIGH });
  output.addVideoTrack(source);
  await output.start();
  let time = 0;
  return {
    async add(rgba, seconds) {
      context.putImageData(new ImageData(rgba, width, height), 0, 0);
      if (w > width) context.drawImage(canvas, width - 1, 0, 1, h, width, 0, 1, h);
      if (h > height) context.drawImage(canvas, 0, height - 1, w, 1, 0, height, w, 1);
      await source.add(time, seconds);
      time += seconds;
    },
    async finish() {
      source.close();
      await output.finalize();
      if (!target.buffer) throw new Error('the video encoder wrote nothing');
      return new Uint8Array(target.buffer);
    },
    cancel: () => output.cancel(),
  };
};
