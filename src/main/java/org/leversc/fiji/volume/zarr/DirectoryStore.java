package org.leversc.fiji.volume.zarr;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;

/** A Zarr hierarchy in a local directory: a key is a file below it. */
public final class DirectoryStore implements ZarrStore {

  private final Path root;

  /**
   * @param root the directory holding the hierarchy's root metadata
   * @throws IOException when it is not a directory
   */
  public DirectoryStore(Path root) throws IOException {
    if (!Files.isDirectory(root)) {
      throw new IOException("not a directory: " + root);
    }
    this.root = root;
  }

  /** The directory this store reads. */
  public Path root() {
    return root;
  }

  @Override
  public byte[] get(String key) throws IOException {
    Path file = resolve(key);
    try {
      return Files.readAllBytes(file);
    } catch (NoSuchFileException e) {
      return null;
    } catch (IOException e) {
      if (Files.isDirectory(file)) {
        return null;
      }
      throw new IOException("cannot read " + file + ": " + e.getMessage(), e);
    }
  }

  @Override
  public byte[] getRange(String key, long offset, int length) throws IOException {
    return read(key, offset, length, false);
  }

  @Override
  public byte[] getSuffix(String key, int length) throws IOException {
    return read(key, 0, length, true);
  }

  private byte[] read(String key, long offset, int length, boolean suffix) throws IOException {
    Path file = resolve(key);
    try (FileChannel channel = FileChannel.open(file, StandardOpenOption.READ)) {
      long size = channel.size();
      long at = suffix ? size - length : offset;
      if (at < 0 || length < 0 || at + length > size) {
        throw new IOException(
            file
                + " holds "
                + size
                + " bytes, not "
                + (suffix ? "a suffix of " : at + " + ")
                + length);
      }
      ByteBuffer buffer = ByteBuffer.allocate(length);
      while (buffer.hasRemaining()) {
        if (channel.read(buffer, at + buffer.position()) < 0) {
          throw new IOException(file + " ended early");
        }
      }
      return buffer.array();
    } catch (NoSuchFileException e) {
      return null;
    }
  }

  @Override
  public String describe(String key) {
    return key.isEmpty() ? root.toString() : root + "/" + key;
  }

  /** A key's file: keys never leave the root (no "..", no absolute paths). */
  private Path resolve(String key) throws IOException {
    for (String part : key.split("/", -1)) {
      if (part.equals("..") || part.contains("\\") || part.contains(":")) {
        throw new IOException("not a key inside " + root + ": " + key);
      }
    }
    if (key.startsWith("/")) {
      throw new IOException("not a key inside " + root + ": " + key);
    }
    return key.isEmpty() ? root : root.resolve(key);
  }
}
