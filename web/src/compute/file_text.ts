// The text of a loaded file, read inside a worker (the compute workers, the elastic-mean worker).
// The page keeps dropped files as Blobs and posts those (a Blob crosses postMessage by reference):
// decoding a motion file on the page and copying its text to a worker held the main thread for
// 160 ms on a 22 MB BVH (40,000 frames), and the page takes motion files of up to 128 MiB.

/** WireError kind of UnreadableFile: the page names the motion in front of the reason. */
export const kUnreadableKind = 'Unreadable';

/** A file that is not motion text (empty, binary) or could not be read; the message is the reason. */
export class UnreadableFile extends Error {
  override name = 'UnreadableFile';
}

// Available in dedicated workers (not in the DOM library the web code is checked against).
declare const FileReaderSync: { new (): { readAsArrayBuffer(blob: Blob): ArrayBuffer } };

/**
 * A file's text, decoded as Blob.text() decodes it (UTF-8, a byte-order mark dropped), and for a
 * File, a copy of its bytes in memory (`copy`), for the page to keep instead: a File can be read
 * only while it is unchanged on disk, and the page reads its files again (a window cut by a
 * manifest, a restarted worker). Workers only.
 */
export function readText(blob: Blob): { text: string; copy: Blob | null } {
  let bytes: ArrayBuffer;
  try {
    bytes = new FileReaderSync().readAsArrayBuffer(blob);
  } catch {
    throw new UnreadableFile('it could not be read again (changed, moved or removed on disk since it was added); add it again');
  }
  return { text: new TextDecoder().decode(bytes), copy: blob instanceof File ? new Blob([bytes]) : null };
}

/** readText of a motion file (AMC, BVH); an empty or binary one is refused before it is parsed. */
export function readMotionText(blob: Blob): { text: string; copy: Blob | null } {
  const read = readText(blob);
  if (read.text.trim() === '') throw new UnreadableFile('the file is empty');
  if (read.text.includes('\0')) throw new UnreadableFile('it holds NUL bytes: a binary file, not motion text');
  return read;
}
