package org.treps.filters;

import org.treps.model.NormalMap;

/**
 * A texture filter that can also act on a normal map, so it may follow {@link NormalMapFilter} in a
 * chain (the seed's Complex chain blurs the normal map).
 */
public interface NormalsFilter extends TextureFilter {
    /** @param src not modified. @return a new map of unit normals, same size */
    NormalMap apply(NormalMap src);
}
