package org.leversc.fiji.volume.zarr;

import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.channels.Channels;
import java.nio.channels.SeekableByteChannel;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.nio.file.attribute.BasicFileAttributes;

/**
 * A Zarr hierarchy in a local directory: a key is a file below it. Every file is resolved to its
 * real path, checked against the store's {@link ZarrAccess} and refused unless it is a regular file
 * before it is opened (a FIFO or a device would block or never end); the path checked is the path
 * opened, without following links again. Reads are bounded by the sizes callers give.
 */
public final class DirectoryStore implements ZarrStore {

  private final Path root;
  private final ZarrAccess access;

  /**
   * A store that may read any file below {@code root} ({@link ZarrAccess#ANY}).
   *
   * @param root the directory holding the hierarchy's root metadata
   * @throws IOException when it is not a directory
   */
  public DirectoryStore(Path root) throws IOException {
    this(root, ZarrAccess.ANY);
  }

  /**
   * @param root the directory holding the hierarchy's root metadata
   * @param access which files may be read (checked for the root too), and how much
   * @throws IOException when it is not a directory, or not one the access allows
   */
  public DirectoryStore(Path root, ZarrAccess access) throws IOException {
    this.access = access;
    Path real;
    try {
      real = root.toRealPath();
    } catch (IOException e) {
      throw new IOException("not a directory: " + root, e);
    }
    if (!access.allowsFile(real)) {
      throw refused(root.toString());
    }
    if (!Files.isDirectory(real, LinkOption.NOFOLLOW_LINKS)) {
      throw new IOException("not a directory: " + root);
    }
    this.root = root;
  }

  /** The directory this store reads. */
  public Path root() {
    return root;
  }

  @Override
  public ZarrLimits limits() {
    return access.limits();
  }

  @Override
  public byte[] get(String key) throws IOException {
    return get(key, Integer.MAX_VALUE - 64);
  }

  @Override
  public byte[] get(String key, long maxBytes) throws IOException {
    Path file = checked(key);
    if (file == null) {
      return null;
    }
    try (SeekableByteChannel channel = open(file)) {
      long size = channel.size();
      if (size > maxBytes) {
        throw ZarrStore.tooLarge(describe(key), maxBytes);
      }
      // Read one byte past the size: a file that grows while it is read is read no further.
      try (InputStream in = Channels.newInputStream(channel)) {
        byte[] bytes = in.readNBytes((int) Math.min(maxBytes + 1, size + 1));
        if (bytes.length > maxBytes) {
          throw ZarrStore.tooLarge(describe(key), maxBytes);
        }
        return bytes;
      }
    } catch (NoSuchFileException e) {
      return null;
    } catch (IOException e) {
      if (e.getMessage() != null && e.getMessage().startsWith(describe(key))) {
        throw e;
      }
      throw new IOException("cannot read " + describe(key) + ": " + e.getMessage(), e);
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
    Path file = checked(key);
    if (file == null) {
      return null;
    }
    try (SeekableByteChannel channel = open(file)) {
      long size = channel.size();
      long at = suffix ? size - length : offset;
      if (at < 0 || length < 0 || at + length > size) {
        throw new IOException(
            describe(key)
                + " holds "
                + size
                + " bytes, not "
                + (suffix ? "a suffix of " : at + " + ")
                + length);
      }
      ByteBuffer buffer = ByteBuffer.allocate(length);
      channel.position(at);
      while (buffer.hasRemaining()) {
        if (channel.read(buffer) < 0) {
          throw new IOException(describe(key) + " ended early");
        }
      }
      return buffer.array();
    } catch (NoSuchFileException e) {
      return null;
    }
  }

  private static SeekableByteChannel open(Path real) throws IOException {
    return Files.newByteChannel(real, StandardOpenOption.READ, LinkOption.NOFOLLOW_LINKS);
  }

  /**
   * The real path of a key's file, checked: null where nothing is there or it is a directory (a
   * missing chunk, a group without that metadata).
   *
   * @throws IOException where the file is one the access does not allow (links resolved; a link
   *     that leads nowhere counts as such), or is not a regular file
   */
  private Path checked(String key) throws IOException {
    Path file = resolve(key);
    Path real;
    try {
      real = file.toRealPath();
    } catch (NoSuchFileException e) {
      if (Files.isSymbolicLink(file)) {
        // A dangling link: refused as a link outside would be, so links tell nothing.
        throw refused(describe(key));
      }
      return null;
    } catch (IOException e) {
      throw refused(describe(key));
    }
    if (!access.allowsFile(real)) {
      throw refused(describe(key));
    }
    BasicFileAttributes attrs =
        Files.readAttributes(real, BasicFileAttributes.class, LinkOption.NOFOLLOW_LINKS);
    if (attrs.isDirectory()) {
      return null;
    }
    if (!attrs.isRegularFile()) {
      throw new IOException(describe(key) + " is not a regular file (a pipe or a device?)");
    }
    return real;
  }

  private static IOException refused(String where) {
    return new IOException(where + " is not a file this viewer may read");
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
