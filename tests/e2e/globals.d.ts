// The helper that page.test.js installs in every page it opens (see `addInitScript` there).
declare function pixelsOf(selector: string): ImageData;
