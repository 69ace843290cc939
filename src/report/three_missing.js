/* Stands in for three.js when the build found no libjs-three: page.js sees
 * no THREE and says the 3D view was not built in. */
