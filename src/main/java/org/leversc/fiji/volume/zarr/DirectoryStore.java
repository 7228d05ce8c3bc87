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
    return resolve(key).toString();
  }

  private Path resolve(String key) {
    if (key.startsWith("/") || key.contains("..") || key.contains("\\")) {
      throw new IllegalArgumentException("not a store key: " + key);
    }
    return key.isEmpty() ? root : root.resolve(key);
  }
}
