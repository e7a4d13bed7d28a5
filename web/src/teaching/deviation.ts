// A marked deviation of the teaching page from the thesis as printed (a typo corrected, another
// convention used): a note with its own style (.deviation) and role, so none is silent.
import { el } from '../common/dom';

export const deviationNote = (text: string): HTMLElement => el('p', { class: 'deviation', role: 'note' }, el('strong', { text: 'Deviation from the thesis: ' }), text);
