// The one-script-tag entry of <crossquad-view> (web/viewer/crossquad_view.ts): the
// demo's static build emits it as crossquad-view.js, next to index.html.
import { defineCrossquadView } from '../viewer/index.js';

defineCrossquadView();
